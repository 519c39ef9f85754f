name: bad
robot:
  urdf: ../../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 1.0}
faults:
  - {kind: rotor_thrust_loss, rotor: 5, remaining_fraction: 0.5, start_s: 1.0}
