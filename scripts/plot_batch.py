#!/usr/bin/python3
"""Plots of a batch (aerowrench batch / merge): each metric against each swept parameter.

Usage: /usr/bin/python3 scripts/plot_batch.py DIR [--format png|pdf|svg]   (Debian's python3, which has matplotlib)

Reads DIR/results.csv and DIR/batch.json and writes DIR/plots/<metric>__<parameter>.png (or .pdf, .svg): one
dot per run with status ok, the mean per value as a line and the 5th-95th percentile band, one
colour per compensation setting (on/off), axes labelled with the unit of the key's suffix
(_radps: rad/s, ...), the legend beside the axes. Failed runs are counted in the legend. Parameters whose
values are not numbers (lists, names) are plotted at evenly spaced positions, labelled with the
value. With two numeric swept parameters, the passivity metrics (passivity_*, docs/passivity.md)
are also drawn against the first with one line per value of the second and one panel per
compensation setting: DIR/plots/<metric>__<first>__by__<second>.png. `aerowrench report DIR`
runs this script and links the plots from DIR/report.md.
"""

import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DESCRIPTIVE = {"seed", "compensation", "rows_in_metrics_window", "sim_time_s"}
COLOURS = {"true": "tab:blue", "false": "tab:red", "": "tab:gray"}


# Unit suffixes of scenario keys and metrics (docs/scenario.md: names carry their unit).
UNITS = [("_radps", "rad/s"), ("_mps2", "m/s²"), ("_mps", "m/s"), ("_Nms2", "N m s²"),
         ("_Ns2", "N s²"), ("_Nm", "N m"), ("_kgm2", "kg m²"), ("_kg_m3", "kg/m³"),
         ("_kg", "kg"), ("_hz", "Hz"), ("_deg", "deg"), ("_rad", "rad"), ("_N", "N"),
         ("_J", "J"), ("_W", "W"), ("_s", "s"), ("_m", "m")]


def with_unit(key):
    """key [unit] when its name ends in a unit suffix; the key alone otherwise."""
    for suffix, unit in UNITS:
        if key.endswith(suffix):
            return f"{key} [{unit}]"
    return key


def number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def percentile(values, p):
    values = sorted(values)
    rank = (len(values) - 1) * p / 100.0
    below = math.floor(rank)
    above = min(below + 1, len(values) - 1)
    return values[below] + (rank - below) * (values[above] - values[below])


def r_status(rows):
    """The statuses other than ok among rows, e.g. "diverged"."""
    return ", ".join(sorted({r["status"] for r in rows if r["status"] != "ok"}))


def plot_interaction(rows, manifest, parameters, metric, comp_key, out, extension):
    """metric against parameters[0], one line per value of parameters[1] (mean over the runs
    with status ok), one panel per compensation setting. Runs that did not end ok are drawn as
    crosses at their value over the window up to where they stopped."""
    first, second = parameters
    settings = sorted({r[comp_key] for r in rows}, reverse=True)
    fig, axes = plt.subplots(1, len(settings), figsize=(5.0 * len(settings), 4.0), squeeze=False,
                             sharey=True)
    seconds = sorted({r[second] for r in rows}, key=number)
    colours = plt.cm.viridis([i / max(1, len(seconds) - 1) for i in range(len(seconds))])
    for ax, setting in zip(axes[0], settings):
        for colour, value in zip(colours, seconds):
            mine = [r for r in rows if r[comp_key] == setting and r[second] == value]
            xs = sorted({number(r[first]) for r in mine})
            points = []
            for x in xs:
                data = [number(r[metric]) for r in mine if number(r[first]) == x
                        and r["status"] == "ok" and number(r[metric]) is not None]
                if data:
                    points.append((x, sum(data) / len(data)))
            if points:
                ax.plot([p[0] for p in points], [p[1] for p in points], "-o", color=colour,
                        markersize=3, label=f"{second} = {value}")
            # Runs that diverged: their value up to the divergence, as a cross.
            failed = [(number(r[first]), number(r[metric])) for r in mine if r["status"] != "ok"
                      and number(r[metric]) is not None]
            if failed:
                ax.plot([f[0] for f in failed], [f[1] for f in failed], "x", color=colour,
                        markersize=7, label=f"{second} = {value}: {r_status(mine)}")
        if metric == "passivity_residual_ratio":
            ax.axhline(1.0, color="0.4", linestyle="--", linewidth=0.8,
                       label="residual = dissipation")
        if min(number(r[first]) for r in rows) > 0:
            ax.set_xscale("log")
        ax.set_xlabel(with_unit(first))
        ax.set_title({"true": "compensation on", "false": "compensation off"}.get(setting, setting),
                     fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=7)
    axes[0][0].set_ylabel(with_unit(metric))
    fig.suptitle(f"{manifest.get('name', '')}: {metric}", fontsize=9)
    fig.tight_layout()
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", f"{metric}__{first}__by__{second}") + "." + extension
    fig.savefig(os.path.join(out, name), dpi=90, bbox_inches="tight")
    plt.close(fig)


def main(argv):
    args = argv[1:]
    extension = "png"
    if len(args) == 3 and args[1] == "--format" and args[2] in ("png", "pdf", "svg"):
        extension = args[2]
        args = args[:1]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    root = args[0]
    with open(os.path.join(root, "batch.json")) as f:
        manifest = json.load(f)
    with open(os.path.join(root, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    parameters = [p for p in manifest["parameters"] if p not in ("controller.compensation",
                                                                  "debug.test_fault")]
    columns = manifest["columns"]
    comp_key = "controller.compensation" if "controller.compensation" in columns else "compensation"
    start = columns.index("reason") + 1
    metrics = [c for c in columns[start:] if c not in manifest["parameters"] and c not in DESCRIPTIVE
               and any(r["status"] == "ok" and number(r[c]) is not None for r in rows)]
    out = os.path.join(root, "plots")
    os.makedirs(out, exist_ok=True)
    for parameter in parameters:
        values = []
        for r in rows:
            if r[parameter] not in values:
                values.append(r[parameter])
        numeric = all(number(v) is not None for v in values)
        if numeric:
            values.sort(key=number)
        position = {v: (number(v) if numeric else i) for i, v in enumerate(values)}
        if parameter == "seed" and len(values) > 1:
            continue  # repetitions: pooled, not a trend
        for metric in metrics:
            fig, ax = plt.subplots(figsize=(6.4, 4.0))
            settings = sorted({r[comp_key] for r in rows}, reverse=True)
            for setting in settings:
                mine = [r for r in rows if r[comp_key] == setting]
                ok = [r for r in mine if r["status"] == "ok" and number(r[metric]) is not None]
                failed = sum(1 for r in mine if r["status"] != "ok")
                colour = COLOURS.get(setting, "tab:green")
                label = {"true": "compensation on", "false": "compensation off"}.get(
                    setting, setting or "runs")
                if failed:
                    label += f" ({failed} failed)"
                ax.scatter([position[r[parameter]] for r in ok], [number(r[metric]) for r in ok],
                           s=10, alpha=0.4, color=colour)
                xs, means, lows, highs = [], [], [], []
                for v in values:
                    data = [number(r[metric]) for r in ok if r[parameter] == v]
                    if not data:
                        continue
                    xs.append(position[v])
                    means.append(sum(data) / len(data))
                    lows.append(percentile(data, 5))
                    highs.append(percentile(data, 95))
                ax.plot(xs, means, "-o", color=colour, label=label, markersize=3)
                ax.fill_between(xs, lows, highs, color=colour, alpha=0.15)
            if not numeric:
                ax.set_xticks(range(len(values)))
                ax.set_xticklabels(values, rotation=20, fontsize=7)
            ax.set_xlabel(with_unit(parameter))
            ax.set_ylabel(with_unit(metric))
            ax.set_title(f"{manifest.get('name', '')}: {metric}", fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0,
                      fontsize=8)
            fig.tight_layout()
            name = re.sub(r"[^A-Za-z0-9_.-]+", "_", f"{metric}__{parameter}") + "." + extension
            fig.savefig(os.path.join(out, name), dpi=90, bbox_inches="tight")
            plt.close(fig)
    numeric = [p for p in parameters if p != "seed"
               and all(number(r[p]) is not None for r in rows)]
    if len(numeric) == 2:
        for metric in metrics:
            if metric.startswith("passivity_"):
                plot_interaction(rows, manifest, numeric, metric, comp_key, out, extension)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
