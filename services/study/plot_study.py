#!/usr/bin/python3
"""Plots of a tweezers-study report.json (matplotlib, Debian's python3-matplotlib).

  tweezers-study-plot REPORT.json OUT_DIR

Writes ablation_success.png and ablation_metrics.png for the named variants, and one
success_vs_<axis>.png per sweep axis (success against the perturbation, 95% Wilson
intervals, the baseline at the axis' nominal value, the paper's 40% as a line).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METRICS = [("time_to_grasp_ms", "time to grasp [ms]"),
           ("touchdown_error_px", "image error, 30 ms after touchdown [px]"),
           ("touchdown_jerk_m_s3", "tip jerk, 30 ms after touchdown [m/s^3]"),
           ("slip_events", "passive-joint slips per trial"),
           ("close_rel_speed_m_s", "grain-to-tip speed at closing [m/s]"),
           ("flip_margin_m_s", "flip margin at the touch [m/s]")]


def cells_by(report):
    out = {}
    for c in report["cells"]:
        out[(c["variant"], c["scenario"])] = c
    return out


def ablations(report, cells, out_dir):
    names = [v["name"] for v in report["variants"] if "axis" not in v]
    if not names:
        return []
    scen = report["scenarios"]
    width = 0.8 / len(scen)
    fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(names)), 4.5))
    for k, s in enumerate(scen):
        xs, ys, lo, hi = [], [], [], []
        for i, n in enumerate(names):
            c = cells.get((n, s))
            if not c:
                continue
            xs.append(i + (k - (len(scen) - 1) / 2) * width)
            ys.append(100 * c["success_rate"])
            lo.append(max(0.0, 100 * (c["success_rate"] - c["success_ci95"][0])))
            hi.append(max(0.0, 100 * (c["success_ci95"][1] - c["success_rate"])))
        ax.bar(xs, ys, width, yerr=[lo, hi], capsize=2, label=s)
    ax.axhline(40, color="grey", ls="--", lw=1, label="paper: 40%")
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=30, ha="right")
    ax.set_ylabel("success [%] (95% Wilson CI)")
    ax.set_ylim(0, 105)
    ax.set_title(f"{report['study']}: success per variant, {report['trials']} trials per cell")
    ax.legend(fontsize=8)
    fig.tight_layout()
    paths = [os.path.join(out_dir, "ablation_success.png")]
    fig.savefig(paths[0], dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(2, 3, figsize=(14, 7))
    for ax, (key, label) in zip(axes.flat, METRICS):
        for k, s in enumerate(scen):
            xs, ys = [], []
            for i, n in enumerate(names):
                c = cells.get((n, s))
                m = c["metrics"][key]["median"] if c else None
                if m is not None:
                    xs.append(i + (k - (len(scen) - 1) / 2) * width)
                    ys.append(m)
            ax.bar(xs, ys, width, label=s)
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(names, rotation=30, ha="right", fontsize=7)
        ax.set_title(label + " (median)", fontsize=9)
    axes.flat[0].legend(fontsize=7)
    fig.tight_layout()
    paths.append(os.path.join(out_dir, "ablation_metrics.png"))
    fig.savefig(paths[1], dpi=110)
    plt.close(fig)
    return paths


def sweeps(report, cells, out_dir):
    paths = []
    for sw in report["sweeps"]:
        axis = sw["axis"]
        variants = [v for v in report["variants"] if v.get("axis") == axis]
        fig, ax = plt.subplots(figsize=(6, 4))
        for s in report["scenarios"]:
            pts = [(v["x"], cells[(v["name"], s)]) for v in variants if (v["name"], s) in cells]
            if sw.get("nominal") is not None and (report["baseline"], s) in cells:
                pts.append((sw["nominal"], cells[(report["baseline"], s)]))
            pts.sort(key=lambda p: p[0])
            xs = [p[0] for p in pts]
            ys = [100 * p[1]["success_rate"] for p in pts]
            lo = [max(0.0, 100 * (p[1]["success_rate"] - p[1]["success_ci95"][0])) for p in pts]
            hi = [max(0.0, 100 * (p[1]["success_ci95"][1] - p[1]["success_rate"])) for p in pts]
            ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label=s)
        ax.axhline(40, color="grey", ls="--", lw=1, label="paper: 40%")
        if sw.get("nominal") is not None:
            ax.axvline(sw["nominal"], color="k", ls=":", lw=1)
        unit = f" [{sw['unit']}]" if sw.get("unit") else ""
        ax.set_xlabel(axis + unit)
        ax.set_ylabel("success [%] (95% Wilson CI)")
        ax.set_ylim(0, 105)
        ax.set_title(f"{report['study']}: success against {axis}")
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = os.path.join(out_dir, f"success_vs_{axis}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        report = json.load(f)
    cells = cells_by(report)
    paths = ablations(report, cells, argv[2]) + sweeps(report, cells, argv[2])
    for p in paths:
        print("plot:", p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
