# Issue 7: sensor faults while the vehicle flies a slow line at 1 m (default sensors): a motion
# capture dropout, an IMU freeze and a burst of 10x motion capture noise. The runtime detects
# each from the messages alone (summary.json faults).
name: sensor_faults
description: Line at 0.3 m/s; mocap dropout, IMU freeze, mocap noise burst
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
  - {kind: sensor_dropout, sensor: motion_capture, start_s: 3.0, duration_s: 0.3}
  - {kind: sensor_freeze, sensor: imu, start_s: 6.0, duration_s: 0.2}
  - {kind: noise_burst, sensor: motion_capture, start_s: 9.0, duration_s: 1.0, noise_scale: 10.0}
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: start}
    - {type: move_to, position_m: [3.0, 0.0, 1.0], speed_mps: 0.3, label: line}
    - {type: hover, duration_s: 2.0, label: end}
