name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
runtime:
  control_period_s: 5
  physics_dt_s: 0.001
