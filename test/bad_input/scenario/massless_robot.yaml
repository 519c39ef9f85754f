# A URDF without a single <inertial> (urdf/no_inertials.urdf): `run` refuses it as `inspect` does.
name: bad
robot:
  urdf: ../urdf/no_inertials.urdf
  vehicle: ../vehicle/all_spins_cw.yaml
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
