name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
runtime:
  delay_periods: 1
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
sensors:
  motion_capture:
    latency_s: 0.02
