#!/usr/bin/env python3
"""The estimator-bandwidth trade-off of Remark 2 on case B, swept from Python: for each natural
frequency omega_n of G(s), the estimator's force error and the position error over the circle,
with and without compensation. Plots both against omega_n.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/estimator_bandwidth_sweep.py

--batch runs the sweep over the batch machinery instead (aerowrench.batch: a child process per
run, results.csv, --jobs at once); the plain loop calls aerowrench.run in this process. A value
the pre-flight gain check refuses (ScenarioError; in a batch, status "error") is left out of the
plot.
"""

import argparse
import pathlib
import shutil

import matplotlib.pyplot as plt
import numpy as np

import aerowrench

KEY = "estimator.natural_frequency_radps"


def sweep_in_process(base, values, overrides):
    results = {True: [], False: []}
    for compensation in (True, False):
        for omega in values:
            scenario = aerowrench.load_scenario(base, overrides={**overrides, KEY: omega})
            try:
                summary, _ = aerowrench.run(scenario, compensation=compensation)
            except aerowrench.ScenarioError as refused:  # e.g. the gain check's verdict
                print(f"omega_n {omega:g}: {refused}")
                results[compensation].append((np.nan, np.nan))
                continue
            results[compensation].append((summary["estimator_force_rms_error_N"],
                                          summary["mean_position_error_m"]))
    return {c: np.array(r, dtype=float) for c, r in results.items()}


def sweep_in_batch(base, values, overrides, out, jobs):
    sweep = out / "sweep.yaml"
    sets = ", ".join(f"{k}: {v}" for k, v in overrides.items())
    sweep.write_text(f"name: py_estimator_bandwidth\nbase: {pathlib.Path(base).resolve()}\n"
                     f"set: {{{sets}}}\nwrite_logs: false\n"
                     f"axes:\n  - key: {KEY}\n    values: {list(values)}\n"
                     "compensation: [true, false]\n")
    batch_dir = out / "batch"
    shutil.rmtree(batch_dir, ignore_errors=True)  # a batch folder takes one sweep, or --resume
    table = aerowrench.batch(sweep, batch_dir, jobs=jobs)["results"]
    results = {}
    for compensation in (True, False):
        flag = "true" if compensation else "false"  # the swept key's text in results.csv
        rows = [i for i, c in enumerate(table["controller.compensation"]) if c == flag]
        order = np.argsort(table[KEY][rows])
        rows = np.array(rows)[order]
        results[compensation] = np.column_stack([table["estimator_force_rms_error_N"][rows],
                                                 table["mean_position_error_m"][rows]])
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--values", type=float, nargs="+", default=[1, 3, 7, 15, 30],
                        help="omega_n [rad/s]")
    parser.add_argument("--duration", type=float, help="simulated seconds (default: all of it)")
    parser.add_argument("--batch", action="store_true", help="over aerowrench.batch")
    parser.add_argument("--jobs", type=int, default=0, help="with --batch: runs at once")
    parser.add_argument("--out", default="out/estimator_bandwidth_py", help="folder of the plot")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    base = aerowrench.data_path("experiments/paper/case_b_pendulum.yaml")
    overrides = {"duration_s": args.duration} if args.duration else {}
    if args.duration:  # a short run stops before the circle: measure over all of it
        overrides.update({"metrics.from_segment": "", "metrics.to_segment": ""})
    results = (sweep_in_batch(base, args.values, overrides, out, args.jobs) if args.batch else
               sweep_in_process(base, args.values, overrides))

    print(f"{'omega_n rad/s':>13} {'compensation':>12} {'f_hat rms err N':>16} {'mean |e_p| m':>13}")
    for compensation, rows in results.items():
        for omega, (force_error, position_error) in zip(args.values, rows):
            print(f"{omega:13g} {str(compensation):>12} {force_error:16.4f} {position_error:13.4f}")

    fig, (force_ax, position_ax) = plt.subplots(1, 2, figsize=(10, 4))
    for compensation, rows in results.items():
        label = "compensation on" if compensation else "compensation off"
        force_ax.plot(args.values, rows[:, 0], "o-", label=label)
        position_ax.plot(args.values, rows[:, 1], "o-", label=label)
    force_ax.set(xscale="log", xlabel="omega_n [rad/s]", ylabel="RMS |f_hat - f| [N]",
                 title="estimator force error")
    position_ax.set(xscale="log", xlabel="omega_n [rad/s]", ylabel="mean |p - p_d| [m]",
                    title="position error")
    force_ax.legend()
    position_ax.legend()
    fig.tight_layout()
    fig.savefig(out / "estimator_bandwidth.png", dpi=120)
    print(f"plot: {out / 'estimator_bandwidth.png'}")


if __name__ == "__main__":
    main()
