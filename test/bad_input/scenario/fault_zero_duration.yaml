name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0}
faults:
  - {kind: sensor_freeze, sensor: imu, start_s: 1.0, duration_s: 0.0}
