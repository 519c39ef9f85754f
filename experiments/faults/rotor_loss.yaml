# Issue 7: rotor 1 (back) loses 30 % of its thrust and reaction torque at t = 5 s while the
# vehicle hovers at 1 m, with the OptiTrack and IMU default sensors. The estimator sees the lost
# thrust as a moment l·ΔT about the paper's y axis (the back drops) and a force ΔT downwards;
# the compensating controller holds the hover and the runtime's detector reads the moment jump
# as rotor 1's lost thrust (summary.json faults).
name: rotor_loss
description: Hover, rotor 1 keeps 70 % of its thrust from t = 5 s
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
faults:
  - {kind: rotor_thrust_loss, rotor: 1, remaining_fraction: 0.7, start_s: 5.0}
trajectory:
  segments:
    - {type: hover, duration_s: 5.0, label: before}
    - {type: hover, duration_s: 10.0, label: after}
metrics:
  from_segment: after
  skip_s: 3.0
