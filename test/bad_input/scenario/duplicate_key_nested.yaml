name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
estimator:
  natural_frequency_radps: 7
  damping_ratio: 1
  natural_frequency_radps: 70
