name: bad
robot:
  urdf: ../../../urdf/pelican_arm.urdf
  initial_position_m: [0.0, 0.0, 1.0]
trajectory:
  segments:
    - {type: hover, duration_s: 1.0, label: hold}
objects:
  - {name: part, shape: mesh, mesh: meshes/flat_square.obj, density_kg_m3: 700.0, position_m: [0.5, 0.0, 0.02]}
tasks:
  - {type: hold, name: wait, duration_s: 0.5}
