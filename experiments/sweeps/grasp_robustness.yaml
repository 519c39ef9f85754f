# Does pick_and_place's friction grasp hold because of its geometry and forces, or by rounding?
# 200 random variations of the pick (the box's position within ±5 mm and yaw within ±10° on the
# table, its mass 0.1–0.3 kg and friction 0.5–1.0, the approach ±3 mm in height), each flown with
# the contact solver at 10, 20 and 50 iterations, physics steps of 1 and 0.5 ms, and the
# project's contact solver and Bullet's own: 200 × 3 × 2 × 2 = 2400 runs of 30 s (~8 min on
# two cores). A run holds when the box never moves more than grasp.slip_tolerance_m (1 cm) in the
# gripper: its tasks_ok and max_grasp_drift_m say so.
#   aerowrench batch experiments/sweeps/grasp_robustness.yaml --out out/grasp_robustness
#   aerowrench report out/grasp_robustness
name: grasp_robustness
description: pick_and_place under random box pose, mass, friction and approach height, per solver
base: ../manipulation/pick_and_place.yaml
write_logs: false
set:
  duration_s: 30.0  # the tasks end at about 24 s; the base's last 26 s are a hover
axes:
  - zipped:
      - {key: 'objects[2].position_m[0]', distribution: {uniform: [0.095, 0.105]}, samples: 200, seed: 1}
      - {key: 'objects[2].position_m[1]', distribution: {uniform: [-0.005, 0.005]}, samples: 200, seed: 2}
      - {key: 'objects[2].rpy_rad[2]', distribution: {uniform: [-0.17453292519943295, 0.17453292519943295]}, samples: 200, seed: 3}
      - {key: 'objects[2].mass_kg', distribution: {uniform: [0.1, 0.3]}, samples: 200, seed: 4}
      - {key: 'objects[2].friction', distribution: {uniform: [0.5, 1.0]}, samples: 200, seed: 5}
      - {key: 'tasks[4].position_m[2]', distribution: {uniform: [-0.273, -0.267]}, samples: 200, seed: 6}
  - key: world.solver_iterations
    values: [10, 20, 50]
  - key: runtime.physics_dt_s
    values: [0.001, 0.0005]
  - key: world.contact_solver
    values: [project, bullet]
