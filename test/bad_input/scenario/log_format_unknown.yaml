name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
log:
  format: parquet
