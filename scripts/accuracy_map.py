#!/usr/bin/env python3
"""An accuracy-versus-cost map from a study's table_by_group.json (scripts/study.py, a study that sweeps a
resolution and Mesh->Realization): per group (one resolution), the mean and spread over realizations of each
metric, its difference from the finest group's mean, and the mean wall time of the time loop.

  <study dir>/accuracy_map.png   per metric: |mean - finest mean| against loop wall time, log-log, error bars the
                                 standard deviation over realizations (the finest group's spread as a dashed line)
  stdout                         the same as a Markdown table (for docs/accuracy.md)

Usage: accuracy_map.py STUDY_DIR --sweep NAME [--finest min|max] [--metrics "m1, m2"] [--r0 M] [--wall V=S,...]
  --sweep   the swept column that sets the resolution (e.g. ds: Mesh->Fine element size)
  --finest  which end of the sweep is the finest (default min: the smallest element size)
  --r0      print the sweep also as R0 / value (the resolution R0/ds)
  --wall    loop wall times measured apart (sweep value = seconds), in place of the study's own: cases that ran
            2 at a time beside other work measure the machine's load, not their cost
"""
import argparse
import json
import math
import os
import sys


def load_groups(directory):
    path = os.path.join(directory, "table_by_group.json")
    if not os.path.exists(path):
        raise SystemExit(f"accuracy_map.py: {path} does not exist (does the study sweep Mesh->Realization?)")
    with open(path) as f:
        return json.load(f)


def number(value):
    return value if isinstance(value, (int, float)) and value is not None and math.isfinite(value) else None


def map_rows(groups, sweep, metrics, finest="min"):
    """Per group, sorted from coarse to fine: (sweep value, wall mean, {metric: (mean, std, n, error)}), the error
    being |mean - finest mean| (None where either is missing)."""
    groups = [g for g in groups if number(g.get(sweep)) is not None]
    if not groups:
        raise SystemExit(f"accuracy_map.py: no group has a value of the sweep '{sweep}'")
    groups.sort(key=lambda g: g[sweep], reverse=(finest == "min"))
    best = groups[-1]
    rows = []
    for g in groups:
        values = {}
        for m in metrics:
            mean, ref = number(g.get(f"{m} mean")), number(best.get(f"{m} mean"))
            values[m] = (mean, number(g.get(f"{m} std")), g.get(f"{m} n"),
                         abs(mean - ref) if mean is not None and ref is not None else None)
        rows.append((g[sweep], number(g.get("loop_wall_s mean")), values))
    return rows


def fmt(v, digits=4):
    return "-" if v is None else f"{v:.{digits}g}"


def markdown(rows, sweep, metrics, r0=None):
    head = [sweep] + (["R0/" + sweep] if r0 else []) + ["loop wall (s)"] + [f"{m} (mean ± std, n)" for m in metrics]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for value, wall, values in rows:
        cells = [fmt(value)] + ([fmt(r0 / value, 3)] if r0 else []) + [fmt(wall, 3)]
        for m in metrics:
            mean, std, n, _ = values[m]
            cells.append(f"{fmt(mean)} ± {fmt(std, 2)} ({n})")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(rows, metrics, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    columns = min(3, len(metrics))
    lines = math.ceil(len(metrics) / columns)
    fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.3 * lines), squeeze=False)
    for ax, m in zip(axes.ravel(), metrics):
        points = [(wall, values[m][3], values[m][1]) for _, wall, values in rows[:-1]
                  if wall and values[m][3] is not None]
        spread = rows[-1][2][m][1]
        if points:
            walls, errors, spreads = zip(*points)
            # Error bars: the spread over realizations, cut at the bottom so that they stay on a log axis.
            lower = [min(sp or 0.0, 0.9 * e) for e, sp in zip(errors, spreads)]
            ax.errorbar(walls, errors, yerr=[lower, [sp or 0.0 for sp in spreads]], fmt="o-", capsize=3)
            if spread:
                ax.axhline(spread, color="0.5", ls="--", lw=1, label="finest: spread")
                ax.legend(fontsize=7)
            floor = min([e for e in errors if e > 0] + ([spread] if spread else []), default=1.0)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_ylim(bottom=0.3 * floor)
        ax.set_title(m, fontsize=9)
        ax.set_xlabel("loop wall time (s)")
        ax.set_ylabel("|mean - finest|")
    for ax in axes.ravel()[len(metrics):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory")
    parser.add_argument("--sweep", required=True)
    parser.add_argument("--finest", choices=("min", "max"), default="min")
    parser.add_argument("--metrics")
    parser.add_argument("--r0", type=float)
    parser.add_argument("--wall")
    a = parser.parse_args(argv)
    groups = load_groups(a.directory)
    metrics = ([m.strip() for m in a.metrics.split(",")] if a.metrics else
               sorted({k[:-5] for g in groups for k in g if k.endswith(" mean")} - {"loop_wall_s", "process_wall_s",
                                                                                  "steps", "updates_per_s"}))
    rows = map_rows(groups, a.sweep, metrics, a.finest)
    if a.wall:
        measured = {float(k): float(v) for k, v in (item.split("=") for item in a.wall.split(","))}
        rows = [(value, measured.get(float(value), wall), values) for value, wall, values in rows]
    print(markdown(rows, a.sweep, metrics, a.r0))
    plot(rows, metrics, os.path.join(a.directory, "accuracy_map.png"))


if __name__ == "__main__":
    sys.exit(main())
