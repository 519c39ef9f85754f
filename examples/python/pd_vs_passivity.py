#!/usr/bin/env python3
"""Case B (the circle with an unmodelled pendulum) flown by your own controller from Python - the
PD of pd_controller.py, with and without the estimator's force - against the built-in passivity
controller. Prints each one's position error over the circle and plots the paths and errors.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/pd_vs_passivity.py --out out/pd
"""

import argparse
import pathlib

import matplotlib.pyplot as plt
import numpy as np

import aerowrench
from pd_controller import PDController


def fly(scenario, controller_of_sim):
    sim = aerowrench.Simulation(scenario)
    obs = sim.reset()
    controller = controller_of_sim(sim)
    info = {"done": False}
    while not info["done"]:
        obs, info = sim.step(controller(obs))
    return info["summary"], sim.log()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--duration", type=float, help="simulated seconds (default: all of it)")
    parser.add_argument("--out", default="out/pd_vs_passivity", help="folder of the plot")
    args = parser.parse_args()
    overrides = {"duration_s": args.duration} if args.duration else {}
    scenario = aerowrench.load_scenario(
        aerowrench.data_path("experiments/paper/case_b_pendulum.yaml"), overrides=overrides)

    flights = {
        "passivity (built in)": fly(scenario, lambda sim: (lambda obs: None)),
        "PD + f_hat (Python)": fly(scenario, PDController.for_simulation),
        "PD (Python)": fly(scenario,
                           lambda sim: PDController.for_simulation(sim, use_estimate=False)),
    }
    print(f"{'controller':<22} {'status':<8} {'mean |e_p| m':>12} {'max |e_p| m':>12}"
          "   (metrics window: the circle, or the whole run if it stops before)")
    for name, (summary, log) in flights.items():
        mean_e, max_e = summary["mean_position_error_m"], summary["max_position_error_m"]
        if mean_e is None:  # the run ended before the circle: the whole run
            mean_e, max_e = float(np.mean(log["e_p_norm_m"])), float(np.max(log["e_p_norm_m"]))
        print(f"{name:<22} {summary['status']:<8} {mean_e:12.4f} {max_e:12.4f}")

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    fig, (path_ax, error_ax) = plt.subplots(1, 2, figsize=(11, 4.5))
    first_log = next(iter(flights.values()))[1]
    path_ax.plot(first_log["p_d_x_W_m"], first_log["p_d_y_W_m"], "k--", label="reference")
    for name, (_, log) in flights.items():
        path_ax.plot(log["p_x_W_m"], log["p_y_W_m"], label=name)
        error_ax.plot(log["t_s"], log["e_p_norm_m"], label=name)
    path_ax.set(xlabel="x_W [m]", ylabel="y_W [m]", title="case B: path", aspect="equal")
    error_ax.set(xlabel="t [s]", ylabel="|p - p_d| [m]", title="position error")
    path_ax.legend(fontsize=8)
    error_ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "pd_vs_passivity.png", dpi=120)
    print(f"plot: {out / 'pd_vs_passivity.png'}")


if __name__ == "__main__":
    main()
