name: bad
robot:
  urdf: ../../../urdf/pelican_arm.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0}
faults:
  - {kind: servo_stall, joint: elbow, start_s: 1.0, duration_s: 0.5}
