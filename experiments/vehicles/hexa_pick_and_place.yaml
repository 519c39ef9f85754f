# experiments/manipulation/pick_and_place.yaml flown by urdf/hexa_arm.urdf (X6 hexacopter, yaw +
# three-pitch arm, two-finger gripper with domed pads; scripts/make_vehicles.py): the same two
# tables, the same 4 cm, 0.2 kg box with friction 0.8, grasped by friction alone, carried 1 m and
# set down on the second table; the same targets (src/experiment/manipulation_table.hpp): every
# task ok, box drift in the palm <= 1 cm, box within 3 cm of the place goal, the change of mean
# f̂_z from the `before_grasp` to the `loaded` hold = −m g within 10 %. The controller knows the
# bare vehicle (below): the arm's and the box's weight reach it only through the estimator.
#
# Why the numbers differ from the Pelican's:
# - The vehicle hovers at 1.10 m (the Pelican 1.0 m). Its legs (feet 0.272 m below the base, at
#   x = ±0.13 m) stand over the tables' edges; at 1.10 m they clear the tops by 12.8 cm. The box's
#   centre is then 0.38 m below the base, 0.29 m from the shoulder (reach 0.12 + 0.10 + 0.0955 m).
# - The arm starts folded with the gripper pointing straight down (robot.joint_targets: the tool
#   at [0.08, 0, −0.29] m in the base frame, gripper pitch q2 + q3 + q4 = 0). Four joints are one
#   too many for a position goal: the inverse kinematics returns the solution nearest the current
#   arm targets, so the gripper's pitch at the box is set by where the reaches start. From the
#   zero pose (arm hanging) `fold` would leave the gripper 94° off vertical and `approach` 51°,
#   the palm's edge on the box (weight check 13 % off; at 5, 20 and 50 solver iterations the box
#   slips 1.3 cm and twice falls off the second table); from this pose the reaches end within
#   6.3° of vertical (pre_grasp −0.8°, approach −4.0°, place −6.2°, clear −4.2°, fold_back
#   −6.3°). `fold` and `fold_back` reach the start pose.
# - The tool point is between the finger domes (urdf/hexa_arm.yaml): approach puts it at the
#   box's mid-height ([0.10, 0, −0.38] m), where the palm clears the box's top by 5 mm, so that
#   the arm rests on nothing in the `before_grasp` hold: a palm pressing on the box shows in f̂_z
#   (the estimator and its compensation then push the vehicle down on it) and spoils the weight
#   check, 29 % off with the approach 3 mm lower (the palm touches: the arm sags 1 mm), 150 %
#   with it 5 mm lower. pre_grasp and clear hold the domes 4 cm higher, the open fingers' pads
#   1 cm above the box's top.
# - lower goes to 1 cm above the grasp height and must end within 3 mm of its goal (the Pelican:
#   2 cm): released while the vehicle still settles, the box was set down 1.1 cm off. place then
#   reaches 1 cm down ([0.10, 0, −0.39] m), which stands the box on the table with the arm's 2 mm
#   sag under the box taken up. Lowered by the vehicle all the way instead, as the Pelican's, the
#   box meets the table while the vehicle still moves and is set down 1.9–2.1 cm off. The target's
#   place goal is the box's start moved by the vehicle from the first go_to to the last carry
#   goal (manipulation_table.hpp), so here it lies 1 cm above the table: the box ends 1.0 cm
#   below it, on the table, 0.2 mm from the spot 1 m from its start.

name: hexa_pick_and_place
description: hexa_arm picks a 0.2 kg box from a table, carries it 1 m, places it on another table
seed: 1
duration_s: 26.0

robot:
  urdf: ../../urdf/hexa_arm.urdf
  initial_position_m: [0.0, 0.0, 1.10]
  joint_targets: {arm_joint_1: 0.0, arm_joint_2: 0.1118, arm_joint_3: -2.0482, arm_joint_4: 1.9364}

nominal:
  # Mass: the bare vehicle's (base and rotors, 1.606 of 2.0392 kg): the arm and the box are
  # unknown to the controller, as in the Pelican's scenario. Inertia: the whole vehicle's with
  # its arm at the grasp pose, about its centre of mass (1.7x the bare vehicle's 0.0278, 0.0305
  # about x and y: the arm hangs 0.4 m below the rotors), as the Pelican's scenario knows its
  # hanging arm's. The attitude gains scale with it (realizable preset; the gain check passes at
  # kappa = 1), so they fit the vehicle that flies; with the bare vehicle's the attitude loop is
  # slower and less damped on the true inertia and the run's largest attitude error nearly
  # doubles (0.67° -> 1.27°). The arm's inertia is a rigid part of the airframe while it holds a
  # pose; its weight, its motion and the box stay unknown. Rotor constants: the vehicle file's.
  mass_kg: 1.606
  inertia_diagonal_kgm2: [0.047, 0.051, 0.049]

world:
  # 10 contact-solver iterations, as the Pelican's scenario. The grasp holds for six box positions
  # within 2 mm of this one at 5, 10, 20 and 50 iterations: box drift in the palm ≤ 2.1 mm, set
  # down within 1 cm of the spot 1 m from its start, every task ok, in all 24 runs
  # (test/experiment/hexa_manipulation_test.cpp checks the six at 10). Measured before the
  # solver's defaults became tolerance 1e-4 and warm start 1 (at tolerance 0, warm start 0.85):
  # about 1.2x the speed of 50 iterations; the 24 runs ≤ 1.6 mm, 1.4 cm of the target's goal,
  # weight check 0.8 % off; ≤ 2.0 mm in 144 lifts that also vary the approach height by ±2 mm
  # and arm_velocity_fraction (0.3; 0.5, the default), ≤ 2.3 mm with 3 N of grip instead of 5.
  # At 2 N (2 μ F = 2.6 N against m (g + a) ≈ 2.4 N at lift-off) it slipped up to 1.2 cm: it
  # holds by friction, with the margin the forces give.
  solver_iterations: 10

objects:
  - {name: table_a, shape: box, size_m: [0.3, 0.3, 0.7], mass_kg: 0.0, position_m: [0.22, 0.0, 0.35]}
  - {name: table_b, shape: box, size_m: [0.3, 0.3, 0.7], mass_kg: 0.0, position_m: [1.22, 0.0, 0.35]}
  - {name: box, shape: box, size_m: [0.04, 0.04, 0.04], mass_kg: 0.2, position_m: [0.10, 0.0, 0.72], friction: 0.8}

grasp:
  object: box
  attach: false

sequencer:
  # The vehicle file's servo gains let the tool sag 1.2 cm forward-down under the arm's own
  # weight at the approach pose (the weight check is then 18 % off, retract times out); x10
  # as the Pelican's leaves 1.3 mm unloaded, 2 mm more under the box. kd x3 (about sqrt(10))
  # keeps each servo's damping ratio.
  arm_kp_scale: 10.0
  arm_kd_scale: 3.0

tasks:
  - {type: go_to, name: hover, position_m: [0.0, 0.0, 1.10], tolerance_m: 0.02}
  - {type: hold, name: settle, duration_s: 3.0}
  - {type: reach, name: fold, frame: vehicle, position_m: [0.08, 0.0, -0.29], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: reach, name: pre_grasp, frame: vehicle, position_m: [0.10, 0.0, -0.34], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: reach, name: approach, frame: vehicle, position_m: [0.10, 0.0, -0.38], tolerance_m: 0.01, timeout_s: 6.0}
  - {type: hold, name: before_grasp, duration_s: 3.0}
  - {type: grasp, name: grasp, grip_force_N: 5.0, timeout_s: 3.0}
  - {type: lift, name: lift, position_m: [0.0, 0.0, 0.15], tolerance_m: 0.03, timeout_s: 8.0}
  - {type: hold, name: loaded, duration_s: 3.0}
  - {type: carry, name: carry, position_m: [1.0, 0.0, 1.25], tolerance_m: 0.03, timeout_s: 10.0}
  - {type: carry, name: lower, position_m: [1.0, 0.0, 1.11], tolerance_m: 0.003, timeout_s: 8.0}
  - {type: place, name: place, frame: vehicle, position_m: [0.10, 0.0, -0.39], tolerance_m: 0.015, timeout_s: 6.0}
  - {type: release, name: release, timeout_s: 3.0}
  - {type: reach, name: clear, frame: vehicle, position_m: [0.10, 0.0, -0.34], tolerance_m: 0.02, timeout_s: 6.0}
  - {type: reach, name: fold_back, frame: vehicle, position_m: [0.08, 0.0, -0.29], tolerance_m: 0.02, timeout_s: 6.0}
  - {type: retract, name: retract, timeout_s: 6.0}
  - {type: hold, name: end, duration_s: 2.0}

trajectory:                   # flown only until the first task's vehicle goal (t = 0)
  segments:
    - {type: hover, duration_s: 1.0, label: start}
