# Case study C of the paper (Section 7.2.3): a fan 1.1 m above the ground blows along the world
# x axis; the vehicle flies the vertical profile 0.6 -> 1.8 -> 0.6 -> 1.1 m at 0.5 m/s through
# its jet, then holds in front of it. The fan's exit plane is 20 cm from the nearest rotor disc
# (0.538 m from the centre of mass: 0.20 + l + rotor radius, sim/aero/disturbance_aero.hpp), and with
# the default jet (40 cm fan, 5.2 m/s) and drag the vehicle feels about 0.8 N along x there.
name: case_c_fan
description: Paper case study C, vertical passes through a fan jet and a hold in front of it
seed: 1
robot:
  urdf: ../../urdf/pelican.urdf
  initial_position_m: [0.0, 0.0, 0.6]
# The nominal vehicle is the paper's Pelican (Section 7.1), stated: without this block the
# controller would know the URDF's robot (the same numbers, to rounding).
nominal:
  mass_kg: 1.2
  inertia_diagonal_kgm2: [3.4e-3, 3.4e-3, 4.7e-3]
  thrust_coeff_Ns2: 1.8e-5
  drag_coeff_Nms2: 8.0e-7
mismatch:
  added_mass_kg: 0.06
  added_mass_position_m: [0.15, 0.1, -0.03]
  inertia_scale: 1.1
  thrust_coeff_scale: 0.97
disturbances:
  - type: fan
    exit_centre_m: [-0.538, 0.0, 1.1]
    direction: [1.0, 0.0, 0.0]
    nozzle_radius_m: 0.2
    exit_speed_mps: 5.2
  - type: drag
trajectory:
  segments:
    - {type: hover, duration_s: 3.0, label: settle}
    - {type: change_altitude, altitude_m: 1.8, speed_mps: 0.5, label: up}
    - {type: change_altitude, altitude_m: 0.6, speed_mps: 0.5, label: down}
    - {type: change_altitude, altitude_m: 1.1, speed_mps: 0.5, label: to_fan}
    - {type: hover, duration_s: 12.0, label: hold}
metrics:
  physical_wrench: true        # log the physical wrench on the base by source (docs/log-format.md)
  from_segment: up
  to_segment: hold
  hold_segment: hold
  hold_skip_s: 4.0
