# Issue 7: the shoulder servo (arm_joint_2) stalls for 2 s from t = 3 s, just before the arm
# swings forward: it holds the position it had, the reach does not get there in time, and the
# runtime detects the stall from the tracking error of a joint that does not move. The vehicle
# keeps hovering (status ok).
name: servo_stall
description: Arm swing with a 2 s shoulder servo stall over the first forward reach
seed: 1
duration_s: 12.0
robot:
  urdf: ../../urdf/pelican_arm_pendulum.urdf
  initial_position_m: [0.0, 0.0, 1.0]
nominal:
  inertia_diagonal_kgm2: [0.015, 0.015, 0.006]
  mass_kg: 1.2                 # the bare vehicle (paper, Section 7.1): arm and payload unknown
  thrust_coeff_Ns2: 1.8e-5
  drag_coeff_Nms2: 8.0e-7
sequencer:
  arm_kp_scale: 10.0
  arm_kd_scale: 3.0
  arm_velocity_fraction: 1.0
  arm_acceleration_radps2: 40.0
  joint_tolerance_rad: 0.05
  stop_on_failure: false
faults:
  - {kind: servo_stall, joint: arm_joint_2, start_s: 3.0, duration_s: 2.0}
tasks:
  - {type: go_to, name: hover, position_m: [0.0, 0.0, 1.0], tolerance_m: 0.02}
  - {type: hold, name: settle, duration_s: 3.0}
  - {type: reach, name: forward_1, frame: vehicle, position_m: [0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: back_1, frame: vehicle, position_m: [-0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: retract, name: retract, timeout_s: 3.0}
  - {type: hold, name: end, duration_s: 2.0}
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: start}
