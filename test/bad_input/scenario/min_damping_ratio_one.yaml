name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
controller:
  min_damping_ratio: 1.0
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
