#!/usr/bin/python3
"""Plots of one run, or a compensated/uncompensated pair, in the style of the paper's Fig. 3, 5, 6.

Reads log.csv as written by src/runtime/csv_log_writer.cpp (world frame W, z up; column names
from CsvLogWriter::column_names) and writes PNGs (or PDF, SVG: --format); legends sit beside
the axes, never over the data; a run's tasks and passes through a fan's jet (summary.json
beside log.csv: tasks, fan_passes) are shaded:

  PREFIX_errors.png  (a) ‖p − p_d‖ [m] and (b) ‖η − η_d‖ [deg] vs time, both logs overlaid
  PREFIX_rotors.png  (c)/(d) commanded rotor speeds [rad/s] of every rotor, one panel per log;
                     rows where the mixer saturated are shaded
  PREFIX_wrench.png  (e)/(f) estimated force [N] and moment [N m] (thin) over the ground truth
                     (wide, faint), of the compensated log (or the only one)
  PREFIX_joints.png  joint positions over their servo targets and servo efforts, a panel per
                     unit (rad, m; N m, N: summary.json joints), only if the log has q_<joint>
  PREFIX_passivity.png  the energy balance of (20) (docs/passivity.md): storages S_p, S_o [J],
                     port powers and the unknown wrench's share [W], and the balance residual
                     [W], both logs overlaid; only if the log has the passivity columns
  PREFIX_sources.png the unknown wrench by physical source (runtime/physical_wrench.hpp): the
                     estimate against the physical external wrench (joints + aero + contacts),
                     then joints, aero, contacts, actuator, mismatch; force [N] left, moment
                     [N m] right, of the compensated log; only if the log has the source columns

Run with Debian's interpreter (the pyenv python3 on PATH has no matplotlib):
  /usr/bin/python3 scripts/plot_run.py --compensated DIR --uncompensated DIR \
      --out PREFIX --title "Case A" [--t-begin S] [--t-end S] [--format png|pdf|svg]
DIR is a run directory holding log.csv, or the CSV file itself. Either log may be omitted (at
least one is needed). Exit code 0 on success, 2 on bad input (message on stderr).
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The paper's legend colours: propeller 1 blue, 2 red, 3 black, 4 green; x blue, y red, z black.
ROTOR_COLOURS = ["tab:blue", "tab:red", "black", "tab:green", "tab:orange", "tab:purple",
                 "tab:brown", "tab:olive"]
AXIS_COLOURS = ["tab:blue", "tab:red", "black"]
AXES = ["x", "y", "z"]
COMPENSATED_STYLE = {"color": "tab:blue", "label": "with compensation"}
UNCOMPENSATED_STYLE = {"color": "tab:red", "label": "without compensation"}


class InputError(Exception):
    pass


# The ground truth is drawn wide and faint under the estimate, so that the estimate (thin, on
# top) can be read where the two agree.
TRUTH_STYLE = {"linewidth": 2.4, "alpha": 0.3, "solid_capstyle": "butt"}


def legend_outside(ax, **kw):
    """The legend to the right of the axes, never over the data."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0,
              fontsize=kw.pop("fontsize", "small"), **kw)


def run_summary(log):
    """summary.json beside the log's log.csv, or {}."""
    import json
    path = os.path.join(os.path.dirname(log.path), "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


TASK_COLOURS = ["#e7f5ff", "#fff4e6", "#ebfbee", "#f8f0fc"]


def shade_tasks(ax, log, labels=True):
    """Light spans over the run's tasks (summary.json `tasks`), named at the top."""
    for k, task in enumerate(run_summary(log).get("tasks", [])):
        start, end = task.get("start_s"), task.get("end_s")
        if not isinstance(start, (int, float)) or not isinstance(end, (int, float)):
            continue
        ax.axvspan(start, end, color=TASK_COLOURS[k % len(TASK_COLOURS)], zorder=0)
        if labels:
            ax.text(0.5 * (start + end), 1.0, task.get("name", ""), rotation=90,
                    transform=ax.get_xaxis_transform(), ha="center", va="top",
                    fontsize="xx-small", color="0.35", clip_on=True)


FAN_PASS_COLOUR = "#d0ebff"


def shade_phases(ax, log, labels=True):
    """The run's tasks (shade_tasks) and its passes through a fan's jet (summary.json
    `fan_passes`), light blue, the first one named in the legend."""
    shade_tasks(ax, log, labels)
    label = "in the fan's jet"
    for p in run_summary(log).get("fan_passes", []):
        start, end = p.get("t_begin_s"), p.get("t_end_s")
        if not isinstance(start, (int, float)) or not isinstance(end, (int, float)):
            continue
        ax.axvspan(start, end, color=FAN_PASS_COLOUR, zorder=0, label=label)
        label = None


class Log:
    """The columns of one log.csv as float arrays, by name."""

    def __init__(self, source):
        path = os.path.join(source, "log.csv") if os.path.isdir(source) else source
        if not os.path.isfile(path):
            raise InputError(f"{path}: no such log file (expected a run directory with log.csv "
                             "or a CSV file)")
        self.path = path
        with open(path, newline="") as f:
            reader = csv.reader(f)
            try:
                self.names = next(reader)
            except StopIteration:
                raise InputError(f"{path}: empty file, expected a header line") from None
            rows = []
            for line_number, row in enumerate(reader, start=2):
                if not row:
                    continue
                if len(row) != len(self.names):
                    raise InputError(f"{path}:{line_number}: {len(row)} fields, expected "
                                     f"{len(self.names)} as in the header")
                try:
                    rows.append([float(v) for v in row])
                except ValueError as e:
                    raise InputError(f"{path}:{line_number}: {e}") from None
        if not rows:
            raise InputError(f"{path}: no data rows")
        data = np.array(rows)
        self.columns = {name: data[:, i] for i, name in enumerate(self.names)}
        for required in ["t_s", "e_p_norm_m", "e_eta_norm_rad"]:
            self.column(required)

    def column(self, name):
        if name not in self.columns:
            raise InputError(f"{self.path}: no column '{name}' (has: {', '.join(self.names)})")
        return self.columns[name]

    def rotor_count(self):
        """Rotors, from the rotor_cmd_<i>_radps columns."""
        return sum(1 for n in self.names if n.startswith("rotor_cmd_"))

    def joints(self):
        """Joint names, from the q_<joint> columns."""
        return [n[2:] for n in self.names if n.startswith("q_")]

    def crop(self, t_begin, t_end):
        t = self.columns["t_s"]
        keep = np.ones_like(t, dtype=bool)
        if t_begin is not None:
            keep &= t >= t_begin
        if t_end is not None:
            keep &= t <= t_end
        if not keep.any():
            raise InputError(f"{self.path}: no rows in the time window [{t_begin}, {t_end}] s "
                             f"(log covers [{t[0]}, {t[-1]}] s)")
        self.columns = {n: c[keep] for n, c in self.columns.items()}


def labelled_logs(compensated, uncompensated):
    """[(log, style, caption)] in drawing order."""
    out = []
    if compensated is not None:
        out.append((compensated, COMPENSATED_STYLE, "with compensation"))
    if uncompensated is not None:
        out.append((uncompensated, UNCOMPENSATED_STYLE, "without compensation"))
    return out


def finish(fig, title, path):
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(path)


def plot_errors(logs, title, path):
    fig, (ax_p, ax_eta) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for ax in (ax_p, ax_eta):
        shade_phases(ax, logs[0][0], labels=ax is ax_p)
    for log, style, _ in logs:
        t = log.column("t_s")
        ax_p.plot(t, log.column("e_p_norm_m"), linewidth=1.0, **style)
        ax_eta.plot(t, np.degrees(log.column("e_eta_norm_rad")), linewidth=1.0, **style)
    ax_p.set_ylabel("position error norm [m]")
    ax_eta.set_ylabel("attitude error norm [deg]")
    ax_eta.set_xlabel("t [s]")
    for ax in (ax_p, ax_eta):
        ax.grid(True, alpha=0.3)
        legend_outside(ax)
    finish(fig, title, path)


def shade_saturation(ax, log):
    """Grey spans over the rows where the mixer clipped a rotor (each row covers ±T/2)."""
    if "mixer_saturated" not in log.columns:
        return
    t = log.column("t_s")
    saturated = log.column("mixer_saturated") > 0.5
    half_period = 0.5 * (t[1] - t[0]) if len(t) > 1 else 0.0
    label = "mixer saturated"
    k = 0
    while k < len(t):
        if not saturated[k]:
            k += 1
            continue
        start = k
        while k < len(t) and saturated[k]:
            k += 1
        ax.axvspan(t[start] - half_period, t[k - 1] + half_period, color="0.85", label=label)
        label = None


def plot_rotors(logs, title, path):
    fig, axes = plt.subplots(len(logs), 1, figsize=(8, 3.2 * len(logs)), sharex=True,
                             squeeze=False)
    for ax, (log, _, caption) in zip(axes[:, 0], logs):
        t = log.column("t_s")
        shade_saturation(ax, log)
        for i in range(log.rotor_count()):
            ax.plot(t, log.column(f"rotor_cmd_{i + 1}_radps"),
                    color=ROTOR_COLOURS[i % len(ROTOR_COLOURS)], linewidth=1.0,
                    label=f"propeller {i + 1}")
        ax.set_ylabel("commanded speed [rad/s]")
        ax.set_title(caption, fontsize="medium")
        ax.grid(True, alpha=0.3)
        legend_outside(ax)
    axes[-1, 0].set_xlabel("t [s]")
    finish(fig, title, path)


def plot_wrench(log, caption, title, path):
    fig, (ax_f, ax_tau) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    t = log.column("t_s")
    for ax, hat, true, unit in ((ax_f, "f_hat", "f_true", "W_N"),
                                (ax_tau, "tau_hat", "tau_true", "W_Nm")):
        shade_phases(ax, log, labels=ax is ax_f)
        for i, a in enumerate(AXES):
            ax.plot(t, log.column(f"{true}_{a}_{unit}"), color=AXIS_COLOURS[i],
                    label=f"truth {a}", **TRUTH_STYLE)
            ax.plot(t, log.column(f"{hat}_{a}_{unit}"), color=AXIS_COLOURS[i], linewidth=0.9,
                    label=f"estimate {a}")
        ax.grid(True, alpha=0.3)
        legend_outside(ax)
    ax_f.set_ylabel("force, world frame [N]")
    ax_tau.set_ylabel("moment, world frame [N m]")
    ax_tau.set_xlabel("t [s]")
    ax_f.set_title(f"estimated (thin) over the true (wide, faint) unknown wrench, {caption}",
                   fontsize="medium")
    finish(fig, title, path)


def plot_joints(log, caption, title, path):
    """One panel per joint unit (rad, m): positions solid over their servo targets dashed, then
    the efforts (N m, N), units from summary.json `joints` (a log without it: rad and N m)."""
    joints = log.joints()
    units = {j.get("name"): j for j in run_summary(log).get("joints", [])}
    position_unit = {j: units.get(j, {}).get("position_unit", "rad") for j in joints}
    effort_unit = {j: units.get(j, {}).get("effort_unit", "N m") for j in joints}
    position_units = sorted(set(position_unit.values()), key=lambda u: u != "rad")
    effort_units = sorted(set(effort_unit.values()), key=lambda u: u != "N m")
    panels = [("q", u) for u in position_units] + [("tau", u) for u in effort_units]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 3 * len(panels)), sharex=True,
                             squeeze=False)
    t = log.column("t_s")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, (kind, unit) in zip(axes[:, 0], panels):
        shade_phases(ax, log, labels=ax is axes[0, 0])
        for k, j in enumerate(joints):
            colour = colours[k % len(colours)]
            if kind == "q" and position_unit[j] == unit:
                ax.plot(t, log.column(f"q_{j}"), color=colour, linewidth=1.0, label=j)
                if f"servo_target_{j}" in log.columns:
                    ax.plot(t, log.column(f"servo_target_{j}"), color=colour, linewidth=0.8,
                            linestyle="--", label=f"{j} target")
            elif kind == "tau" and effort_unit[j] == unit:
                ax.plot(t, log.column(f"tau_{j}"), color=colour, linewidth=1.0, label=j)
        ax.set_ylabel(f"joint position [{unit}]" if kind == "q" else f"servo effort [{unit}]")
        ax.grid(True, alpha=0.3)
        legend_outside(ax)
    axes[-1, 0].set_xlabel("t [s]")
    axes[0, 0].set_title(f"joints (dashed: servo targets), {caption}", fontsize="medium")
    finish(fig, title, path)


PASSIVITY_COLUMNS = ["storage_translational_J", "storage_rotational_J",
                     "port_power_translational_W", "port_power_rotational_W",
                     "port_power_wrench_W", "residual_translational_W", "residual_rotational_W"]


def plot_passivity(logs, title, path):
    fig, (ax_s, ax_p, ax_r) = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for log, style, caption in logs:
        t = log.column("t_s")
        colour = style["color"]
        ax_s.plot(t, log.column("storage_translational_J"), color=colour, linewidth=1.0,
                  label=f"S_p, {caption}")
        ax_s.plot(t, log.column("storage_rotational_J"), color=colour, linewidth=1.0,
                  linestyle="--", label=f"S_o, {caption}")
        ports = log.column("port_power_translational_W") + log.column("port_power_rotational_W")
        ax_p.plot(t, ports, color=colour, linewidth=1.0, label=f"ports, {caption}")
        ax_p.plot(t, log.column("port_power_wrench_W"), color=colour, linewidth=1.0,
                  linestyle=":", label=f"unknown wrench's share, {caption}")
        residual = log.column("residual_translational_W") + log.column("residual_rotational_W")
        ax_r.plot(t, residual, color=colour, linewidth=1.0, label=caption)
    ax_s.set_ylabel("storage [J]")
    ax_s.set_yscale("symlog", linthresh=1e-4)
    ax_p.set_ylabel("port power [W]")
    ax_r.set_ylabel("dS/dt − (ports − dissipation) [W]")
    ax_r.set_xlabel("t [s]")
    ax_s.set_title("energy balance of (20): storages, port powers, residual", fontsize="medium")
    for ax in (ax_s, ax_p, ax_r):
        ax.grid(True, alpha=0.3)
        legend_outside(ax)
    finish(fig, title, path)


SOURCES = ["joints", "aero", "contacts", "actuator", "mismatch"]
EXTERNAL_SOURCES = ["joints", "aero", "contacts"]


def source_columns():
    return [f"{q}_{s}_{a}_W_{u}" for s in SOURCES for q, u in (("f", "N"), ("tau", "Nm"))
            for a in AXES]


def plot_sources(log, caption, title, path):
    fig, axes = plt.subplots(len(SOURCES) + 1, 2, figsize=(11, 12), sharex=True)
    t = log.column("t_s")
    for col, (q, unit, name) in enumerate((("f", "N", "force [N]"), ("tau", "Nm", "moment [N m]"))):
        top = axes[0][col]
        hat = "f_hat" if q == "f" else "tau_hat"
        for i, a in enumerate(AXES):
            external = sum(log.column(f"{q}_{s}_{a}_W_{unit}") for s in EXTERNAL_SOURCES)
            top.plot(t, log.column(f"{hat}_{a}_W_{unit}"), color=AXIS_COLOURS[i], linewidth=1.0,
                     label=f"estimate {a}")
            top.plot(t, external, color=AXIS_COLOURS[i], linewidth=1.0, linestyle="--",
                     alpha=0.8, label=f"physical external {a}")
        top.set_ylabel(f"estimate vs\nexternal, {name}", fontsize="small")
        for row, source in enumerate(SOURCES, start=1):
            ax = axes[row][col]
            for i, a in enumerate(AXES):
                ax.plot(t, log.column(f"{q}_{source}_{a}_W_{unit}"), color=AXIS_COLOURS[i],
                        linewidth=1.0, label=a)
            ax.set_ylabel(f"{source}, {name}", fontsize="small")
        axes[-1][col].set_xlabel("t [s]")
    for row in axes:
        for ax in row:
            ax.grid(True, alpha=0.3)
    # Legends below the panels, never over the data: the top row's pairs, then the axes.
    handles, labels = axes[0][0].get_legend_handles_labels()
    source_handles, source_labels = axes[1][0].get_legend_handles_labels()
    fig.legend(handles + source_handles, labels + [f"source {a}" for a in source_labels],
               loc="lower center", ncol=5, fontsize="small")
    axes[0][0].set_title(f"unknown wrench by physical source (W), {caption}", fontsize="medium")
    if title:
        fig.suptitle(title)
    fig.tight_layout(rect=(0.0, 0.06, 1.0, 1.0))
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(path)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--compensated", help="run directory (with log.csv) or CSV, "
                        "wrench compensation on")
    parser.add_argument("--uncompensated", help="run directory or CSV, compensation off")
    parser.add_argument("--out", required=True, help="output prefix: writes PREFIX_errors.png, "
                        "PREFIX_rotors.png, PREFIX_wrench.png (and PREFIX_joints.png)")
    parser.add_argument("--title", default="", help='figure title, e.g. "Case A"')
    parser.add_argument("--t-begin", type=float, help="plot from this time [s]")
    parser.add_argument("--t-end", type=float, help="plot up to this time [s]")
    parser.add_argument("--format", choices=("png", "pdf", "svg"), default="png",
                        help="file format of the figures (PREFIX_errors.pdf, ...)")
    args = parser.parse_args(argv)
    if args.compensated is None and args.uncompensated is None:
        parser.error("give --compensated DIR, --uncompensated DIR or both")
    for name in ("t_begin", "t_end"):
        value = getattr(args, name)
        if value is not None and not math.isfinite(value):
            parser.error(f"--{name.replace('_', '-')} = {value}: expected a finite time")

    try:
        compensated = Log(args.compensated) if args.compensated else None
        uncompensated = Log(args.uncompensated) if args.uncompensated else None
        logs = labelled_logs(compensated, uncompensated)
        for log, _, _ in logs:
            log.crop(args.t_begin, args.t_end)
        out_dir = os.path.dirname(args.out)
        if out_dir:
            os.makedirs(out_dir, exist_ok=True)
        plot_errors(logs, args.title, f"{args.out}_errors.{args.format}")
        plot_rotors(logs, args.title, f"{args.out}_rotors.{args.format}")
        main_log, _, caption = logs[0]
        plot_wrench(main_log, caption, args.title, f"{args.out}_wrench.{args.format}")
        if main_log.joints():
            plot_joints(main_log, caption, args.title, f"{args.out}_joints.{args.format}")
        if all(c in log.columns for log, _, _ in logs for c in PASSIVITY_COLUMNS):
            plot_passivity(logs, args.title, f"{args.out}_passivity.{args.format}")
        if all(c in main_log.columns for c in source_columns()):
            plot_sources(main_log, caption, args.title, f"{args.out}_sources.{args.format}")
    except InputError as e:
        print(f"plot_run.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
