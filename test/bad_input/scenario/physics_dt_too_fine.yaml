name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
runtime:
  physics_dt_s: 1e-12
