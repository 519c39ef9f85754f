# A yaw goal on a reach task: reach takes position_m, frame, tolerance_m, timeout_s, not yaw_rad.
name: task_key_of_another_type
duration_s: 5.0
robot:
  urdf: ../../../urdf/pelican_arm.urdf
  initial_position_m: [0.0, 0.0, 1.0]
tasks:
  - {type: go_to, position_m: [0.0, 0.0, 1.0], yaw_rad: 0.5}
  - {type: reach, frame: vehicle, position_m: [0.18, 0.0, -0.15], yaw_rad: 0.5}
trajectory:
  segments:
    - {type: hover, duration_s: 1.0}
