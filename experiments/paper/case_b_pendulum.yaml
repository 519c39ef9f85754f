# Case study B of the paper (Section 7.2.2): the circle of case A with a pendulum of 0.15 kg and
# 0.21 m hooked 15 cm off the vehicle's vertical axis (urdf/pelican_pendulum.urdf), which the
# controller does not know. Same small uncertainties and sensors as case A.
name: case_b_pendulum
description: Paper case study B, circle with an unmodelled pendulum
seed: 1
robot:
  urdf: ../../urdf/pelican_pendulum.urdf
  initial_position_m: [0.0, 0.0, 1.0]
# The nominal vehicle is the paper's Pelican (Section 7.1), stated: without this block the
# controller would know the URDF's robot, pendulum included.
nominal:
  mass_kg: 1.2
  inertia_diagonal_kgm2: [3.4e-3, 3.4e-3, 4.7e-3]
  thrust_coeff_Ns2: 1.8e-5
  drag_coeff_Nms2: 8.0e-7
mismatch:
  added_mass_kg: 0.06
  added_mass_position_m: [0.15, 0.1, -0.03]
  inertia_scale: 1.1
  thrust_coeff_scale: 0.97
trajectory:
  segments:
    - {type: go_to, position_m: [0.83, 0.0, 1.0], max_speed_mps: 0.5, label: reach}
    - {type: hover, duration_s: 2.0, label: settle}
    - type: circle
      through_m: [[0.83, 0.0, 1.0], [0.0, 0.83, 1.0], [-0.83, 0.0, 1.0]]
      speed_mps: 0.5
      laps: 3
      label: circle
    - {type: hover, duration_s: 2.0, label: end}
metrics:
  physical_wrench: true        # log the physical wrench on the base by source (docs/log-format.md)
  from_segment: circle
  to_segment: circle
