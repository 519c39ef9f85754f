# Issue 5: a held payload released mid-air, a step in the unknown force. The pelican_arm picks a
# 0.3 kg box from a table (grasp plus attachment: a latch), climbs, moves clear of the table and
# hovers at (-0.5, 0, 1.3); at the `drop` task the gripper opens and the box falls. Target: the
# vehicle stays within 10 cm of the hover point after the drop.
name: payload_drop
description: Release a held 0.3 kg payload while hovering
seed: 1
duration_s: 40.0

robot:
  urdf: ../../urdf/pelican_arm.urdf
  initial_position_m: [0.0, 0.0, 1.0]

nominal:
  # The controller knows the inertia of the vehicle with its hanging arm (about 4x the bare
  # Pelican's about x and y; the attitude gains scale with it); with the bare Pelican's the
  # attitude loop is too fast for the true inertia and a held box shakes the vehicle into a
  # growing pitch oscillation. Mass: the bare vehicle's, the arm and payload are unknown.
  inertia_diagonal_kgm2: [0.015, 0.015, 0.006]
  mass_kg: 1.2                 # the bare vehicle (paper, Section 7.1): arm and payload unknown
  thrust_coeff_Ns2: 1.8e-5
  drag_coeff_Nms2: 8.0e-7

world:
  # 20 contact-solver iterations instead of 50: the friction grasp still holds (box drift in
  # the palm 0.08 mm, `aerowrench manipulation` checks it) at 1.16x the speed (summary.json's
  # real_time_factor, `aerowrench run` on one core: 125-129 vs 109-110); at 10 it holds as well
  # (0.08 mm).
  solver_iterations: 20

objects:
  - {name: table, shape: box, size_m: [0.3, 0.3, 0.7], mass_kg: 0.0, position_m: [0.22, 0.0, 0.35]}
  - {name: payload, shape: box, size_m: [0.04, 0.04, 0.04], mass_kg: 0.3, position_m: [0.10, 0.0, 0.72], friction: 0.8}

grasp:
  object: payload
  attach: true

sequencer:
  arm_kp_scale: 10.0
  arm_kd_scale: 3.0
  arm_velocity_fraction: 0.3
  joint_tolerance_rad: 0.05

tasks:
  - {type: go_to, name: hover, position_m: [0.0, 0.0, 1.0], tolerance_m: 0.02}
  - {type: hold, name: settle, duration_s: 3.0}
  - {type: reach, name: fold, frame: vehicle, position_m: [0.02, 0.0, -0.24], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: reach, name: pre_grasp, frame: vehicle, position_m: [0.10, 0.0, -0.22], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: reach, name: approach, frame: vehicle, position_m: [0.10, 0.0, -0.27], tolerance_m: 0.01, timeout_s: 6.0}
  - {type: grasp, name: grasp, grip_force_N: 6.0, timeout_s: 3.0}
  - {type: lift, name: lift, position_m: [0.0, 0.0, 0.3], tolerance_m: 0.03, timeout_s: 8.0}
  - {type: carry, name: clear_table, position_m: [-0.5, 0.0, 1.3], tolerance_m: 0.03, timeout_s: 10.0}
  - {type: hold, name: loaded, duration_s: 5.0}
  - {type: release, name: drop, timeout_s: 3.0}
  - {type: hold, name: after_drop, duration_s: 8.0}

trajectory:                   # flown only until the first task's vehicle goal (t = 0)
  segments:
    - {type: hover, duration_s: 1.0, label: start}

metrics:
  physical_wrench: true        # log the physical wrench on the base by source (docs/log-format.md)
