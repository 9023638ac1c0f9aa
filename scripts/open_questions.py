#!/usr/bin/env python3
"""The answers to the paper's open questions (docs/open-questions.md) from the tables of their studies
(scripts/study.py: input/studies/kink_angle*.xml, stepover_jump*.xml, rough_ensemble*.xml): Markdown tables on
stdout and a figure.

Usage:
  open_questions.py kink STUDY_DIR [--figure PNG]       per bend angle, with and without damage: the share of
                                                       realizations that pass the bend, the arrest along it and the
                                                       branch; the critical angle(s) where the majority outcome
                                                       changes, with an error bar
  open_questions.py stepover STUDY_DIR [--figure PNG]  the jump map over width and overlap, per step sense and
                                                       damage
  open_questions.py rough STUDY_DIR [--figure PNG]     per roughness: how often the rupture arrests, where, the
                                                       stresses left on the fault (tau / -sigma_n where stopped,
                                                       tau and -sigma_n everywhere) against the prestress and
                                                       their correlation with the slope, the damage against the
                                                       slope (means over the seeds)
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rupture_analysis as ra  # noqa: E402
from study import mean_and_spread  # noqa: E402


def load_rows(directory):
    """The finished rows of a study's table.json."""
    with open(os.path.join(directory, "table.json")) as f:
        return [r for r in json.load(f) if r.get("status") == "finished"]


def study_R0(directory, fault):
    """R0 (m) of `fault` as the study's first case with results wrote it to its summary.json (all the cases of an
    open-question study share the depth, so the scales)."""
    for name in sorted(os.listdir(directory)):
        scales = ra.summary_scales(os.path.join(directory, name, "output"), fault)
        if name.startswith("case_") and scales is not None:
            return scales["R0"]
    raise SystemExit(f"open_questions.py: no case of {directory} has a summary.json with fault '{fault}'")


def _number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _flag(value):
    return value in (True, "true")


def pass_fractions(rows, key="passes bend"):
    """{(damage, alpha): (passing realizations, realizations)} of the kink study's rows."""
    out = {}
    for r in rows:
        k = (_flag(r.get("damage")), float(r["alpha"]))
        done, total = out.get(k, (0, 0))
        out[k] = (done + (1 if r.get(key) is True else 0), total + 1)
    return out


def critical_angles(fractions, damage):
    """The angles where the majority outcome (passes the bend or not) changes between neighbouring swept angles,
    for one damage setting: a list of (low, high, estimate, error): the estimate is the mid-point, the error half
    the gap; where a realization disagrees with the majority at either neighbour, the error grows to the whole
    gap (the realizations themselves do not settle the outcome there)."""
    angles = sorted(a for d, a in fractions if d == damage)
    out = []
    for low, high in zip(angles[:-1], angles[1:]):
        (pl, nl), (ph, nh) = fractions[(damage, low)], fractions[(damage, high)]
        if (2 * pl > nl) != (2 * ph > nh):
            unanimous = pl in (0, nl) and ph in (0, nh)
            out.append((low, high, 0.5 * (low + high), (0.5 if unanimous else 1.0) * (high - low)))
    return out


def kink_table(rows):
    """Markdown: per angle and damage, the passes, the arrest along the bend and the branch."""
    lines = ["| alpha (deg) | damage | passes the bend | arrest along bend (R0) | branch length (R0) "
             "| branch angle (deg) | angle to the Coulomb planes (deg) |", "|---|---|---|---|---|---|---|"]
    fractions = pass_fractions(rows)
    for damage in (True, False):
        for alpha in sorted(a for d, a in fractions if d == damage):
            mine = [r for r in rows if _flag(r.get("damage")) == damage and float(r["alpha"]) == alpha]
            cells = []
            for m in ("arrest along bend in R0", "branch length in R0", "branch angle",
                      "branch angle to conjugate planes"):
                mean, std, n = mean_and_spread(r.get(m) for r in mine)
                cells.append("-" if mean is None else f"{mean:.2f}" + (f" ± {std:.2f}" if std is not None else ""))
            p, n = fractions[(damage, alpha)]
            lines.append(f"| {alpha:g} | {'yes' if damage else 'no'} | {p} of {n} | " + " | ".join(cells) + " |")
    for damage in (True, False):
        found = critical_angles(fractions, damage)
        text = "; ".join(f"{e:g} ± {err:g} deg (between {lo:g} and {hi:g})" for lo, hi, e, err in found)
        lines.append(f"\nCritical angle(s) {'with' if damage else 'without'} damage: {text or 'none in the range'}")
    return "\n".join(lines)


def kink_figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    for damage, colour in ((True, "tab:red"), (False, "tab:blue")):
        mine = [r for r in rows if _flag(r.get("damage")) == damage and _number(r.get("arrest along bend in R0"))]
        ax.plot([float(r["alpha"]) for r in mine], [r["arrest along bend in R0"] for r in mine], "o", color=colour,
                alpha=0.7, label=("with" if damage else "without") + " damage")
    ax.set_xlabel("bend angle alpha (deg; > 0: towards the compressional side)")
    ax.set_ylabel("arrest along the bend (R0)")
    ax.legend(loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def stepover_table(rows):
    """Markdown: per step sense and damage, the jump (delay in s) over width (rows) and overlap (columns)."""
    widths = sorted({float(r["width"]) for r in rows})
    overlaps = sorted({float(r["overlap"]) for r in rows})
    lines = []
    for compressional in (False, True):
        for damage in (True, False):
            mine = {(float(r["width"]), float(r["overlap"])): r for r in rows
                    if _flag(r.get("compressional")) == compressional and _flag(r.get("damage")) == damage}
            if not mine:
                continue
            lines += [f"\n{'Compressional' if compressional else 'Dilational'} step, "
                      f"{'with' if damage else 'without'} damage: jump (delay after the first fault's rupture "
                      "reached its tip, s), '-' no jump, blank not run",
                      "| width \\ overlap (m) | " + " | ".join(f"{o:g}" for o in overlaps) + " |",
                      "|---|" + "---|" * len(overlaps)]
            for w in widths:
                cells = []
                for o in overlaps:
                    r = mine.get((w, o))
                    if r is None:
                        cells.append("")
                    elif r.get("jumps step") is True:
                        d = r.get("jump delay")
                        cells.append("jump" + (f" ({d:.2f})" if _number(d) else ""))
                    else:
                        cells.append("-")
                lines.append(f"| {w:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def stepover_figure(rows, path, R0):
    """The jump maps of stepover_table as four panels (dilational and compressional, with damage and without):
    width (in R0) against overlap (in R0), a filled circle coloured by the delay where the rupture jumped, a cross
    where it did not (R0 in m)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.2), sharex=True, sharey=True)
    delays = [float(r["jump delay"]) for r in rows if _number(r.get("jump delay"))]
    top = max(delays) if delays else 1.0
    image = None
    for row, compressional in enumerate((False, True)):
        for col, damage in enumerate((True, False)):
            ax = axes[row, col]
            mine = [r for r in rows
                    if _flag(r.get("compressional")) == compressional and _flag(r.get("damage")) == damage]
            jumped = [r for r in mine if r.get("jumps step") is True]
            missed = [r for r in mine if r.get("jumps step") is not True]
            ax.scatter([float(r["overlap"]) / R0 for r in missed], [float(r["width"]) / R0 for r in missed],
                       marker="x", color="k")
            if jumped:
                image = ax.scatter([float(r["overlap"]) / R0 for r in jumped], [float(r["width"]) / R0 for r in jumped],
                                   c=[float(r["jump delay"]) if _number(r.get("jump delay")) else top for r in jumped],
                                   vmin=0.0, vmax=top, s=60, cmap="viridis")
            ax.set_title(f"{'compressional' if compressional else 'dilational'}, "
                         f"{'with' if damage else 'without'} damage")
            ax.set_yscale("log")
            if row == 1:
                ax.set_xlabel("overlap (R0)")
            if col == 0:
                ax.set_ylabel("width (R0)")
    fig.suptitle("circle: the rupture jumps (colour: delay), cross: it does not")
    if image is not None:
        fig.colorbar(image, ax=axes, label="delay after the first fault's tip (s)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


ROUGH_COLUMNS = [  # (metric, heading): each cell the mean over the seeds ± their standard deviation
    ("rupture extent in R0", "rupture extent (R0)"),
    ("median slip rate at end", "median slip rate at the end (m/s)"),
    ("stopped share", "stopped at the end (share of the ruptured points)"),
    ("opened share", "open at the end (share)"),
    ("residual ratio mean", "tau / -sigma_n where stopped: mean"),
    ("residual ratio std", "its spread"),
    ("residual shear mean", "residual tau (MPa), every ruptured point: mean"),
    ("residual shear std", "its spread (MPa)"),
    ("residual shear slope correlation", "its correlation with the slope"),
    ("residual normal mean", "-sigma_n (MPa): mean"),
    ("residual normal std", "its spread (MPa)"),
    ("residual normal slope correlation", "its correlation with the slope"),
    ("prestress shear std", "at t = 0: spread of tau (MPa)"),
    ("prestress shear slope correlation", "its correlation with the slope"),
    ("prestress normal std", "spread of -sigma_n (MPa)"),
    ("prestress normal slope correlation", "its correlation with the slope"),
    ("zone width", "zone width (m)"),
]


def rough_table(rows):
    """Markdown: per beta, over the seeds: arrests, then the ROUGH_COLUMNS (with the number of seeds that gave a
    value where some did not)."""
    lines = ["| beta | seeds | ruptures the whole fault | " + " | ".join(h for _, h in ROUGH_COLUMNS) + " |",
             "|---|---|---|" + "---|" * len(ROUGH_COLUMNS)]
    for beta in sorted({float(r["beta"]) for r in rows}):
        mine = [r for r in rows if float(r["beta"]) == beta]
        whole = sum(1 for r in mine if r.get("ruptures whole fault") is True)
        cells = []
        for m, _ in ROUGH_COLUMNS:
            mean, std, n = mean_and_spread(r.get(m) for r in mine)
            cell = "-" if mean is None else f"{mean:.3g}" + (f" ± {std:.2g}" if std is not None else "")
            cells.append(cell + (f" (n = {n})" if mean is not None and n < len(mine) else ""))
        lines.append(f"| {beta:g} | {len(mine)} | {whole} of {len(mine)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def binned_profile(rows, metric):
    """{beta: [(bin centre, mean over seeds, std, n)]} of a profile metric ([[centre, value], ...]) against the
    slope or the curvature."""
    out = {}
    for beta in sorted({float(r["beta"]) for r in rows}):
        bins = {}
        for r in rows:
            if float(r["beta"]) == beta and isinstance(r.get(metric), list):
                for centre, value in r[metric]:
                    bins.setdefault(centre, []).append(value)
        out[beta] = [(c,) + mean_and_spread(v) for c, v in sorted(bins.items())]
    return out


def rough_figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.2))
    for row, (against, unit) in enumerate((("slope", "local slope (deg)"), ("curvature", "curvature (1/km)"))):
        for ax, metric, label in ((axes[row, 0], f"weakened per km against {against}", "weakened interfaces per km"),
                                  (axes[row, 1], f"zone width against {against}", "zone width (m)")):
            for beta, points in binned_profile(rows, metric).items():
                points = [p for p in points if p[1] is not None]
                ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] or 0.0 for p in points],
                            fmt="o-", capsize=3, label=f"beta = {beta:g}")
            ax.set_xlabel(unit)
            ax.set_ylabel(label)
            ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("question", choices=["kink", "stepover", "rough"])
    parser.add_argument("study_dir")
    parser.add_argument("--figure")
    a = parser.parse_args(argv)
    rows = load_rows(a.study_dir)
    if not rows:
        print(f"open_questions.py: {a.study_dir} has no finished case", file=sys.stderr)
        return 2
    print({"kink": kink_table, "stepover": stepover_table, "rough": rough_table}[a.question](rows))
    if a.figure and a.question == "stepover":
        stepover_figure(rows, a.figure, study_R0(a.study_dir, "main"))
    elif a.figure:
        (kink_figure if a.question == "kink" else rough_figure)(rows, a.figure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
