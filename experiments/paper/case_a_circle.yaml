# Case study A of the paper (Section 7.2.1): three laps of a circle of radius 0.83 m through
# three points at 1 m altitude, at 0.5 m/s. The vehicle starts in the air at rest (the paper
# leaves out take-off, landing and reaching the first point; its metrics cover the circle only).
#
# "Small uncertainties are present" (7.2.1): the paper's Fig. 3(e) shows a force estimate along
# z, a mass or thrust that differs from the nominal. Stated here as the model mismatch: the true
# vehicle carries 60 g that the controller does not know (markers, cables, a camera) mounted
# 18 cm from the axis, so its centre of mass sits 8.6 mm off the centre of the rotor plane; its
# inertia is 10 % larger and its rotors give 3 % less thrust than the nominal rho_u. With the
# default gains the centre-of-mass offset alone tilts the vehicle by about 4 degrees, which
# the uncompensated controller turns into a position error of a few centimetres (paper: about
# 5 cm). Sensors: the OptiTrack and IMU defaults (runtime/motion_capture.hpp, runtime/imu.hpp).
name: case_a_circle
description: Paper case study A, circle at 0.5 m/s, small model uncertainties
seed: 1
robot:
  urdf: ../../urdf/pelican.urdf
  initial_position_m: [0.0, 0.0, 1.0]
# The nominal vehicle is the paper's Pelican (Section 7.1), stated: without this block the
# controller would know the URDF's robot (the same numbers, to rounding).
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
