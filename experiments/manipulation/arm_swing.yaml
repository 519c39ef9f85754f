# Issue 5: the arm swings fast through its range while the vehicle hovers; the pendulum under
# the base swings too (pelican_arm_pendulum). Vehicle-frame reach goals alternately forward of
# and behind the shoulder (the arm swings through joint 2's range) at full servo speed; the
# moving arm's reaction is unknown to the controller. Target: compensated mean ‖e_p‖ <= 0.5 ×
# uncompensated (without compensation most of the error is the arm's unknown weight).
name: arm_swing
description: Hover while the arm sweeps fast through its range (arm and pendulum)
seed: 1
duration_s: 35.0

robot:
  urdf: ../../urdf/pelican_arm_pendulum.urdf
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

sequencer:
  arm_kp_scale: 10.0
  arm_kd_scale: 3.0
  arm_velocity_fraction: 1.0
  arm_acceleration_radps2: 40.0
  joint_tolerance_rad: 0.05
  stop_on_failure: false      # a timed-out reach does not end the sweep

tasks:
  - {type: go_to, name: hover, position_m: [0.0, 0.0, 1.0], tolerance_m: 0.02}
  - {type: hold, name: settle, duration_s: 3.0}
  - {type: reach, name: forward_1, frame: vehicle, position_m: [0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: back_1, frame: vehicle, position_m: [-0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: forward_2, frame: vehicle, position_m: [0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: back_2, frame: vehicle, position_m: [-0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: forward_3, frame: vehicle, position_m: [0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: back_3, frame: vehicle, position_m: [-0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: forward_4, frame: vehicle, position_m: [0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: back_4, frame: vehicle, position_m: [-0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: forward_5, frame: vehicle, position_m: [0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: back_5, frame: vehicle, position_m: [-0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: forward_6, frame: vehicle, position_m: [0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: reach, name: back_6, frame: vehicle, position_m: [-0.18, 0.0, -0.15], tolerance_m: 0.03, timeout_s: 3.0}
  - {type: retract, name: retract, timeout_s: 3.0}
  - {type: hold, name: end, duration_s: 3.0}

trajectory:                   # flown only until the first task's vehicle goal (t = 0)
  segments:
    - {type: hover, duration_s: 1.0, label: start}

metrics:
  physical_wrench: true        # log the physical wrench on the base by source (docs/log-format.md)
