# The circle of the paper's case study A (Section 7.2.1: three laps of radius 0.83 m at 1 m
# altitude, 0.5 m/s) flown by urdf/small_quad.urdf, the Crazyflie-class quadrotor (27 g, cf2x conventions), with the shipped
# defaults and no hand tuning: no nominal block (the controller knows the robot itself, arm
# included, from the URDF and urdf/small_quad.yaml), the default gains fitted to the vehicle (summary
# gain_time_scale), and small uncertainties in the spirit of case A: an unknown point mass off
# the axis, 10 % more inertia and 3 % less thrust than the controller knows.
name: small_quad_circle
description: Case A circle, Crazyflie-class quadrotor (27 g, cf2x conventions)
seed: 1
robot:
  urdf: ../../urdf/small_quad.urdf
  initial_position_m: [0.0, 0.0, 1.0]
mismatch:
  added_mass_kg: 0.0015                # a marker and a cable, 5.6 % of the vehicle
  added_mass_position_m: [0.02, 0.015, -0.005]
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
