#!/usr/bin/python3
"""Plots of a manipulation experiment with and without compensation (`aerowrench manipulation`).

Reads the two log.csv (src/runtime/csv_log_writer.cpp; world frame W, z up) and writes PNGs,
both runs overlaid (with compensation blue, without red, as in scripts/plot_run.py):

  PREFIX_path.png    end-effector path p_tool_W (solid) and vehicle base p (dotted), x–z and
                     x–y views
  PREFIX_joints.png  joint positions q_<joint> and servo efforts tau_<joint> vs time, one panel
                     per joint
  PREFIX_wrench.png  estimated (solid) and true (dashed) unknown force and moment, x, y, z, one
                     panel each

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
from plot_run import (AXES, COMPENSATED_STYLE, UNCOMPENSATED_STYLE, InputError, Log,  # noqa: E402
                      finish, plt)


def runs(with_log, without_log):
    return [(with_log, COMPENSATED_STYLE), (without_log, UNCOMPENSATED_STYLE)]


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
    ax_xz.set_xlabel("x [m]")
    ax_xz.set_ylabel("z [m]")
    ax_xz.set_title("end-effector path, side view (x–z)", fontsize="medium")
    ax_xy.set_xlabel("x [m]")
    ax_xy.set_ylabel("y [m]")
    ax_xy.set_title("top view (x–y)", fontsize="medium")
    for ax in (ax_xz, ax_xy):
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    finish(fig, title, path)


def plot_joints(logs, title, path):
    joints = logs[0][0].joints()
    if not joints:
        raise InputError(f"{logs[0][0].path}: no q_<joint> columns")
    fig, axes = plt.subplots(2, len(joints), figsize=(3.2 * len(joints), 6), sharex=True,
                             squeeze=False)
    for k, j in enumerate(joints):
        for log, style in logs:
            t = log.column("t_s")
            axes[0][k].plot(t, log.column(f"q_{j}"), color=style["color"], linewidth=1.0,
                            label=style["label"])
            axes[1][k].plot(t, log.column(f"tau_{j}"), color=style["color"], linewidth=0.8,
                            label=style["label"])
        axes[0][k].set_title(j, fontsize="medium")
        axes[1][k].set_xlabel("t [s]")
        for row in (0, 1):
            axes[row][k].grid(True, alpha=0.3)
    axes[0][0].set_ylabel("joint position [rad or m]")
    axes[1][0].set_ylabel("servo effort [N m or N]")
    axes[0][0].legend(loc="best", fontsize="small")
    finish(fig, title, path)


def plot_wrench(logs, title, path):
    fig, axes = plt.subplots(2, 3, figsize=(13, 6), sharex=True)
    for row, (hat, true, unit, label) in enumerate(
            (("f_hat", "f_true", "W_N", "force [N]"), ("tau_hat", "tau_true", "W_Nm",
                                                       "moment [N m]"))):
        for i, a in enumerate(AXES):
            ax = axes[row][i]
            for log, style in logs:
                t = log.column("t_s")
                ax.plot(t, log.column(f"{hat}_{a}_{unit}"), color=style["color"],
                        linewidth=1.0, label=f"estimate, {style['label']}")
                ax.plot(t, log.column(f"{true}_{a}_{unit}"), color=style["color"],
                        linewidth=0.8, linestyle="--", alpha=0.7,
                        label=f"truth, {style['label']}")
            ax.set_title(f"{label.split()[0]} {a} (W)", fontsize="medium")
            ax.grid(True, alpha=0.3)
            if i == 0:
                ax.set_ylabel(label)
            if row == 1:
                ax.set_xlabel("t [s]")
    axes[0][0].legend(loc="best", fontsize="x-small")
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
