#!/usr/bin/env python3
"""The Python step loop against the C++ run on case B (experiments/paper/case_b_pendulum.yaml),
pinned to one core: real-time factors and the per-step overhead of Python. Prints figures; it
asserts nothing (ctest runs it short as a smoke test).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/step_loop_bench.py

Loops, each over the same scenario and seed, timed from the first period to the last (the
scenario's build, ~0.1 s, is left out of all of them):
  run         aerowrench.run(): the whole run in C++ (the CLI's speed; summary wall_time_s)
  step(None)  Simulation.step() with the built-in passivity controller
  replay      a trivial Python controller: a table lookup, the rotor speeds `run` commanded
              (the same flight, through the rotor-speed command path)
  pd          the PD controller of examples/python/pd_controller.py (~40 small numpy operations)
"""

import argparse
import os
import pathlib
import sys
import time

import numpy as np

import aerowrench

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "examples" / "python"))
from pd_controller import PDController  # noqa: E402


def step_loop(scenario, make_controller):
    sim = aerowrench.Simulation(scenario)
    obs = sim.reset()
    controller = make_controller(sim)
    info = {"done": False}
    periods = 0
    start = time.perf_counter()
    while not info["done"]:
        obs, info = sim.step(controller(obs))
        periods += 1
    wall_s = time.perf_counter() - start
    return wall_s, info["t_s"], periods


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--duration", type=float, default=30.0, help="simulated seconds per loop")
    parser.add_argument("--repeats", type=int, default=3, help="best of N per loop")
    parser.add_argument("--all-cores", action="store_true", help="do not pin to one core")
    args = parser.parse_args()
    if not args.all_cores:
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    path = aerowrench.data_path("experiments/paper/case_b_pendulum.yaml")
    scenario = aerowrench.load_scenario(path, overrides={"duration_s": args.duration})

    def run_loop():
        summary, _ = aerowrench.run(scenario)
        return summary["wall_time_s"], summary["sim_time_s"], summary["sim_time_s"] / scenario.period_s

    _, reference_log = aerowrench.run(scenario)
    rotors = sorted(k for k in reference_log if k.startswith("rotor_cmd_"))
    replayed = np.column_stack([reference_log[k] for k in rotors])

    def replay(sim):
        return lambda obs: replayed[obs["period_index"]]

    loops = {
        "run": run_loop,
        "step(None)": lambda: step_loop(scenario, lambda sim: (lambda obs: None)),
        "replay": lambda: step_loop(scenario, replay),
        "pd": lambda: step_loop(scenario, PDController.for_simulation),
    }
    print(f"case B, {args.duration:g} s simulated, control period {scenario.period_s * 1e3:g} ms, "
          f"{'all cores' if args.all_cores else 'one core'}, best of {args.repeats}")
    print(f"{'loop':<12} {'sim s':>7} {'wall s':>8} {'x real time':>12} {'us/period':>10} "
          f"{'+us vs run':>11}")
    run_us = None
    for name, loop in loops.items():
        wall_s, sim_s, periods = min((loop() for _ in range(args.repeats)),
                                     key=lambda r: r[0] / max(r[1], 1e-9))
        us = wall_s / max(periods, 1) * 1e6
        if run_us is None:
            run_us = us
        print(f"{name:<12} {sim_s:7.2f} {wall_s:8.3f} {sim_s / wall_s:12.1f} {us:10.1f} "
              f"{us - run_us:11.1f}")


if __name__ == "__main__":
    main()
