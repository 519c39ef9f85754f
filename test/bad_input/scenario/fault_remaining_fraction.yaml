name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0}
faults:
  - {kind: rotor_thrust_loss, rotor: 1, remaining_fraction: 1.5, start_s: 1.0}
