#!/usr/bin/python3
"""Plots of a manipulation experiment with and without compensation (`aerowrench manipulation`).

Reads the two log.csv (src/runtime/csv_log_writer.cpp; world frame W, z up) and writes PNGs,
both runs overlaid (with compensation blue, without red, as in scripts/plot_run.py):

  PREFIX_path.png    end-effector path p_tool_W (solid) and vehicle base p (dotted), x–z and
                     x–y (top) views, with the tool at the end of each grasp and place task and
                     the object's final position (summary.json)
  PREFIX_joints.png  joint positions q_<joint> over their servo targets (dashed) and servo
                     efforts tau_<joint> vs time, one panel per joint, each in its own units
                     (summary.json joints: rad or m, N m or N)
  PREFIX_wrench.png  estimated (thin) over the true (wide, faint) unknown force and moment, x, y,
                     z, one panel each
Tasks (summary.json beside the log with compensation) are shaded and named; legends sit beside
the axes, never over the data; --format pdf or svg writes those instead of PNG.

Run with Debian's interpreter (the pyenv python3 on PATH has no matplotlib):
  /usr/bin/python3 scripts/plot_manipulation.py --with DIR --without DIR --out PREFIX \
      [--title T]
DIR is a run directory holding log.csv, or the CSV file itself. Exit code 0 on success, 2 on
bad input (message on stderr).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import (AXES, COMPENSATED_STYLE, TRUTH_STYLE, UNCOMPENSATED_STYLE,  # noqa: E402
                      InputError, Log, finish, legend_outside, plt, run_summary, shade_tasks)


def runs(with_log, without_log):
    return [(with_log, COMPENSATED_STYLE), (without_log, UNCOMPENSATED_STYLE)]


def tool_at(log, t_s):
    """p_tool_W at the last row at or before t_s, or None."""
    t = log.column("t_s")
    rows = [k for k in range(len(t)) if t[k] <= t_s]
    if not rows:
        return None
    return [log.column(f"p_tool_{a}_W_m")[rows[-1]] for a in AXES]


def mark_tasks(log, ax_xz, ax_xy):
    """The tool at the end of each grasp and place task, and the object's final position
    (summary.json beside the log with compensation)."""
    summary = run_summary(log)
    markers = {"grasp": ("v", "grasp point"), "place": ("^", "place point")}
    seen = set()
    for task in summary.get("tasks", []):
        kind = task.get("kind")
        if kind not in markers or not isinstance(task.get("end_s"), (int, float)):
            continue
        p = tool_at(log, task["end_s"])
        if p is None:
            continue
        marker, label = markers[kind]
        for ax, (i, j) in ((ax_xz, (0, 2)), (ax_xy, (0, 1))):
            ax.plot(p[i], p[j], marker, color="tab:green", markersize=8,
                    label=None if label in seen else label)
        seen.add(label)
    obj = summary.get("object_final_position_m")
    if isinstance(obj, list) and all(isinstance(v, (int, float)) for v in obj):
        for ax, (i, j) in ((ax_xz, (0, 2)), (ax_xy, (0, 1))):
            ax.plot(obj[i], obj[j], "s", color="tab:orange", markersize=8,
                    label="object, final")


def plot_path(logs, title, path):
    fig, (ax_xz, ax_xy) = plt.subplots(1, 2, figsize=(11, 5))
    for log, style in logs:
        tool = [log.column(f"p_tool_{a}_W_m") for a in AXES]
        base = [log.column(f"p_{a}_W_m") for a in AXES]
        for ax, (i, j) in ((ax_xz, (0, 2)), (ax_xy, (0, 1))):
            ax.plot(tool[i], tool[j], color=style["color"], linewidth=1.0,
                    label=f"tool, {style['label']}")
            ax.plot(base[i], base[j], color=style["color"], linewidth=0.8, linestyle=":",
                    label=f"base, {style['label']}")
    mark_tasks(logs[0][0], ax_xz, ax_xy)
    ax_xz.set_xlabel("x [m]")
    ax_xz.set_ylabel("z [m]")
    ax_xz.set_title("end-effector path, side view (x–z)", fontsize="medium")
    ax_xy.set_xlabel("x [m]")
    ax_xy.set_ylabel("y [m]")
    ax_xy.set_title("top view (x–y)", fontsize="medium")
    for ax in (ax_xz, ax_xy):
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
    legend_outside(ax_xy)
    finish(fig, title, path)


def plot_joints(logs, title, path):
    joints = logs[0][0].joints()
    if not joints:
        raise InputError(f"{logs[0][0].path}: no q_<joint> columns")
    fig, axes = plt.subplots(2, len(joints), figsize=(3.2 * len(joints), 6), sharex=True,
                             squeeze=False)
    units = {u.get("name"): u for u in run_summary(logs[0][0]).get("joints", [])}
    for k, j in enumerate(joints):
        for log, style in logs:
            t = log.column("t_s")
            axes[0][k].plot(t, log.column(f"q_{j}"), color=style["color"], linewidth=1.0,
                            label=style["label"])
            if f"servo_target_{j}" in log.columns:
                axes[0][k].plot(t, log.column(f"servo_target_{j}"), color=style["color"],
                                linewidth=0.8, linestyle="--",
                                label=f"servo target, {style['label']}")
            axes[1][k].plot(t, log.column(f"tau_{j}"), color=style["color"], linewidth=0.8,
                            label=style["label"])
        for row in (0, 1):
            shade_tasks(axes[row][k], logs[0][0], labels=row == 0)
        axes[0][k].set_title(j, fontsize="medium")
        axes[0][k].set_ylabel(f"position [{units.get(j, {}).get('position_unit', 'rad')}]")
        axes[1][k].set_ylabel(f"servo effort [{units.get(j, {}).get('effort_unit', 'N m')}]")
        axes[1][k].set_xlabel("t [s]")
        for row in (0, 1):
            axes[row][k].grid(True, alpha=0.3)
    legend_outside(axes[0][-1])
    finish(fig, title, path)


def plot_wrench(logs, title, path):
    fig, axes = plt.subplots(2, 3, figsize=(13, 6), sharex=True)
    for row, (hat, true, unit, label) in enumerate(
            (("f_hat", "f_true", "W_N", "force [N]"), ("tau_hat", "tau_true", "W_Nm",
                                                       "moment [N m]"))):
        for i, a in enumerate(AXES):
            ax = axes[row][i]
            shade_tasks(ax, logs[0][0], labels=row == 0)
            for log, style in logs:
                t = log.column("t_s")
                ax.plot(t, log.column(f"{true}_{a}_{unit}"), color=style["color"],
                        label=f"truth, {style['label']}", **TRUTH_STYLE)
            for log, style in logs:
                t = log.column("t_s")
                ax.plot(t, log.column(f"{hat}_{a}_{unit}"), color=style["color"],
                        linewidth=0.9, label=f"estimate, {style['label']}")
            ax.set_title(f"{label.split()[0]} {a} (W)", fontsize="medium")
            ax.grid(True, alpha=0.3)
            if i == 0:
                ax.set_ylabel(label)
            if row == 1:
                ax.set_xlabel("t [s]")
    legend_outside(axes[0][-1], fontsize="x-small")
    finish(fig, title, path)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--with", dest="with_dir", required=True,
                        help="run directory (with log.csv) or CSV, compensation on")
    parser.add_argument("--without", dest="without_dir", required=True,
                        help="run directory or CSV, compensation off")
    parser.add_argument("--out", required=True, help="output prefix: writes PREFIX_path.png, "
                        "PREFIX_joints.png, PREFIX_wrench.png")
    parser.add_argument("--title", default="", help="figure title")
    parser.add_argument("--format", choices=("png", "pdf", "svg"), default="png",
                        help="file format of the figures (PREFIX_path.pdf, ...)")
    args = parser.parse_args(argv)
    try:
        logs = runs(Log(args.with_dir), Log(args.without_dir))
        out_dir = os.path.dirname(args.out)
        if out_dir:
            os.makedirs(out_dir, exist_ok=True)
        plot_path(logs, args.title, f"{args.out}_path.{args.format}")
        plot_joints(logs, args.title, f"{args.out}_joints.{args.format}")
        plot_wrench(logs, args.title, f"{args.out}_wrench.{args.format}")
    except InputError as e:
        print(f"plot_manipulation.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
