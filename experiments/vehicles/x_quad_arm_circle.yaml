# The circle of the paper's case study A (Section 7.2.1: three laps of radius 0.83 m at 1 m
# altitude, 0.5 m/s) flown by urdf/x_quad_arm.urdf, the X-layout quadrotor with a 2-joint arm (1.41 kg), with the shipped
# defaults and no hand tuning: no nominal block (the controller knows the robot itself, arm
# included, from the URDF and urdf/x_quad_arm.yaml), the default gains fitted to the vehicle (summary
# gain_time_scale), and small uncertainties in the spirit of case A: an unknown point mass off
# the axis, 10 % more inertia and 3 % less thrust than the controller knows.
name: x_quad_arm_circle
description: Case A circle, X-layout quadrotor with a 2-joint arm (1.41 kg)
seed: 1
robot:
  urdf: ../../urdf/x_quad_arm.urdf
  initial_position_m: [0.0, 0.0, 1.0]
mismatch:
  added_mass_kg: 0.07                  # a camera the controller does not know, 5 % of the vehicle
  added_mass_position_m: [0.1, 0.07, -0.02]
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
  from_segment: circle
  to_segment: circle
