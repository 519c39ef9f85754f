# Issue 5: pick a 0.2 kg box from one table with the pelican_arm, carry it 1 m, place it on a
# second table. The vehicle hovers 1 m up; the arm folds (so that its sweep clears the table
# edge), reaches over the box, grasps it by friction, the vehicle lifts and carries it, the arm
# places it, releases it, folds back and retracts. The controller's nominal model knows neither
# the arm nor the box: the estimator sees both (weight check: the change of f̂_z between the
# `before_grasp` and `loaded` holds is −m g).
name: pick_and_place
description: Pick a 0.2 kg box from a table, carry it 1 m, place it on another table
seed: 1
duration_s: 50.0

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
  # 10 contact-solver iterations instead of 50, at 1.14x the speed (pick_and_place's
  # real_time_factor in summary.json, `aerowrench run` on one core: 165-168 vs 144-147): the grasp
  # (the pelican_arm's domed pads, 8 N per finger) holds as well at 10 as at 20 and 50, with
  # either contact solver and dt 1 or 0.5 ms — in 2394 of 2400 random variations of the box's
  # pose, mass and friction and of the approach height
  # (experiments/sweeps/grasp_robustness.yaml; the margins of each parameter: docs/grasping.md).
  # The box sleeps while it rests on a table (sleep_speed_mps), and the fingers wake it.
  solver_iterations: 10

objects:
  - {name: table_a, shape: box, size_m: [0.3, 0.3, 0.7], mass_kg: 0.0, position_m: [0.22, 0.0, 0.35]}
  - {name: table_b, shape: box, size_m: [0.3, 0.3, 0.7], mass_kg: 0.0, position_m: [1.22, 0.0, 0.35]}
  - {name: box, shape: box, size_m: [0.04, 0.04, 0.04], mass_kg: 0.2, position_m: [0.10, 0.0, 0.72], rpy_rad: [0.0, 0.0, 0.0], friction: 0.8}

grasp:
  object: box
  attach: false

sequencer:
  arm_kp_scale: 10.0          # the shipped arm servos sag ~2.5 cm under the box
  arm_kd_scale: 3.0
  arm_velocity_fraction: 0.3
  joint_tolerance_rad: 0.05

tasks:
  - {type: go_to, name: hover, position_m: [0.0, 0.0, 1.0], tolerance_m: 0.02}
  - {type: hold, name: settle, duration_s: 3.0}
  - {type: reach, name: fold, frame: vehicle, position_m: [0.02, 0.0, -0.24], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: reach, name: pre_grasp, frame: vehicle, position_m: [0.10, 0.0, -0.22], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: reach, name: approach, frame: vehicle, position_m: [0.10, 0.0, -0.27], tolerance_m: 0.01, timeout_s: 6.0}
  - {type: hold, name: before_grasp, duration_s: 3.0}
  # 8 N per finger of the servos' 10 N: the domes' friction must also hold the box against
  # turning about the pinch axis when it is grasped off its centre (with 5 N a box 4.6 mm off
  # along x moved 8.3 mm in the gripper, with 8 N 0.6 mm; experiments/sweeps/grasp_robustness.yaml)
  - {type: grasp, name: grasp, grip_force_N: 8.0, timeout_s: 3.0}
  - {type: lift, name: lift, position_m: [0.0, 0.0, 0.15], tolerance_m: 0.03, timeout_s: 8.0}
  - {type: hold, name: loaded, duration_s: 3.0}
  - {type: carry, name: carry, position_m: [1.0, 0.0, 1.15], tolerance_m: 0.03, timeout_s: 10.0}
  - {type: carry, name: lower, position_m: [1.0, 0.0, 1.0], tolerance_m: 0.02, timeout_s: 8.0}
  - {type: place, name: place, frame: vehicle, position_m: [0.10, 0.0, -0.268], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: release, name: release, timeout_s: 3.0}
  - {type: reach, name: clear, frame: vehicle, position_m: [0.10, 0.0, -0.22], tolerance_m: 0.02, timeout_s: 6.0}
  - {type: reach, name: fold_back, frame: vehicle, position_m: [0.02, 0.0, -0.24], tolerance_m: 0.02, timeout_s: 6.0}
  - {type: retract, name: retract, timeout_s: 6.0}
  - {type: hold, name: end, duration_s: 2.0}

trajectory:                   # flown only until the first task's vehicle goal (t = 0)
  segments:
    - {type: hover, duration_s: 1.0, label: start}

metrics:
  physical_wrench: true        # log the physical wrench on the base by source (docs/log-format.md)
