# A hover of 1e300 s: the run's length comes from the trajectory (duration_s: 0).
name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1e300, label: hold}
