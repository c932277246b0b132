#!/usr/bin/env python3
"""Figures of a tweezers-trials run, as vector (SVG, PDF) and PNG files.

    scripts/plot_trials.py OUT_DIR [--formats svg,pdf,png]

Reads OUT_DIR/report.json and, per scenario, the first trial's frames: its --trace CSV
(trace_<scenario>_<trial>.csv) where the run wrote one, else <scenario>_trajectory.csv
(ground truth only). Writes per scenario fig_<scenario>.{svg,pdf,png}: (a) target and
tip in the image plane, (b) x and (c) z against time, with the trial's events marked
(first sight, touchdown, phase switch, close, grasped: the last two need --trace), as
the paper's Figs. 9-10; and, when the run measured end-to-end latency
(latency_us.csv, real time), latency_histogram.{svg,pdf,png} on log axes with p50, p99
and max marked. Each figure's footer names the commit, host and seed it came from.
Prints the files written, one a line. Exit 1 when matplotlib is missing (python3-matplotlib).
"""
import argparse
import csv
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
except ImportError:  # the caller (tweezers-trials) reports this line
    sys.stderr.write("plot_trials.py: matplotlib is missing (apt-get install python3-matplotlib)\n")
    sys.exit(1)

TARGET = "#d62728"
TIP = "#1f77b4"
EVENT_STYLE = {
    "first sight": ("#2ca02c", (0, (1, 1.5))),
    "touchdown": ("#8c564b", (0, (4, 2))),
    "phase switch": ("#9467bd", (0, (6, 2, 1, 2))),
    "close": ("#ff7f0e", (0, (2, 2))),
    "grasped": ("#000000", "solid"),
}
OUTCOME_GRASPED = 1
GRASP_CLOSE = 2

matplotlib.rcParams.update({
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "svg.fonttype": "none",  # text stays text in the SVG
    "pdf.fonttype": 42,  # TrueType in the PDF, as publishers ask
    "axes.spines.top": False,
    "axes.spines.right": False,
})


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def column(rows, name):
    return [number(r.get(name)) for r in rows]


def first_index(values, predicate):
    for i, v in enumerate(values):
        if not math.isnan(v) and predicate(v):
            return i
    return None


def events(rows, t_ms, traced):
    """The trial's events as (name, index of the frame) in time order."""
    found = []
    i = first_index(column(rows, "visible"), lambda v: v >= 1)
    if i is not None:
        found.append(("first sight", i))
    i = first_index(column(rows, "tip_on_table"), lambda v: v >= 1)
    if i is not None:
        found.append(("touchdown", i))
    if traced:
        phase = column(rows, "phase")
        first = first_index(phase, lambda v: True)
        if first is not None:
            i = first_index(phase[first:], lambda v: v != phase[first])
            if i is not None:
                found.append(("phase switch", first + i))
        i = first_index(column(rows, "grasp"), lambda v: v == GRASP_CLOSE)
        if i is not None:
            found.append(("close", i))
    i = first_index(column(rows, "outcome"), lambda v: v == OUTCOME_GRASPED)
    if i is not None:
        found.append(("grasped", i))
    return sorted(found, key=lambda e: t_ms[e[1]])


def footer(fig, report, extra):
    p = report.get("provenance", {})
    commit = p.get("commit", "unknown")
    text = "tweezers %s%s, %s, %s mode, seed %s%s" % (
        commit[:12], " (dirty)" if p.get("dirty") else "", p.get("host", "?"),
        report.get("mode", "?"), report.get("seed", "?"), extra)
    fig.text(0.005, 0.005, text, fontsize=5.5, color="0.45", ha="left", va="bottom")


def save(fig, out_dir, stem, formats, written):
    for ext in formats:
        path = os.path.join(out_dir, "%s.%s" % (stem, ext))
        fig.savefig(path, dpi=200 if ext == "png" else None)
        written.append(path)
    plt.close(fig)


def line_pair(ax, t, target, tip):
    # The target wide and pale under the tip thin and dashed (dashes in points, not
    # samples): where they coincide both stay visible.
    ax.plot(t, target, color=TARGET, lw=2.6, alpha=0.45, solid_capstyle="butt", label="target")
    ax.plot(t, tip, color=TIP, lw=1.0, dashes=(3, 1.5), label="tweezers tip")


def mark_events(ax, t_ms, found):
    for name, i in found:
        color, style = EVENT_STYLE[name]
        ax.axvline(t_ms[i], color=color, ls=style, lw=0.9, label="%s %.0f ms" % (name, t_ms[i]))


def scenario_figure(out_dir, report, scenario, rows, traced, trial, formats, written):
    t = column(rows, "t")
    t0 = next((v for v in t if not math.isnan(v)), 0.0)
    t_ms = [(v - t0) * 1e3 for v in t]
    target_u = [u if v >= 1 else math.nan
                for u, v in zip(column(rows, "true_target_u"), column(rows, "visible"))]
    target_v = [u if v >= 1 else math.nan
                for u, v in zip(column(rows, "true_target_v"), column(rows, "visible"))]
    mm = lambda name: [v * 1e3 for v in column(rows, name)]
    found = events(rows, t_ms, traced)

    fig, (a, b, c) = plt.subplots(1, 3, figsize=(7.2, 2.7),
                                  gridspec_kw={"width_ratios": [1.15, 1, 1]})
    a.plot(target_u, target_v, color=TARGET, lw=2.6, alpha=0.45, solid_capstyle="butt")
    a.plot(column(rows, "true_tip_u"), column(rows, "true_tip_v"), color=TIP, lw=1.0,
           dashes=(3, 1.5))
    tip_u, tip_v = column(rows, "true_tip_u"), column(rows, "true_tip_v")
    for name, i in found:
        color, _ = EVENT_STYLE[name]
        a.plot([tip_u[i]], [tip_v[i]], marker="o", ms=3.5, color=color, ls="none")
    a.set_xlabel("u [px]")
    a.set_ylabel("v [px]")
    a.invert_yaxis()  # image rows grow downward
    a.set_aspect("equal", adjustable="datalim")
    a.set_title("(a) image plane")

    line_pair(b, t_ms, mm("target_x"), mm("tip_x"))
    mark_events(b, t_ms, found)
    b.set_xlabel("t [ms]")
    b.set_ylabel("x [mm]")
    b.set_title("(b) x against time")
    line_pair(c, t_ms, mm("target_z"), mm("tip_z"))
    mark_events(c, t_ms, found)
    c.set_xlabel("t [ms]")
    c.set_ylabel("z [mm]")
    c.set_title("(c) z against time")

    # One legend for the three panels, below them: off the data.
    handles, labels = b.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), frameon=False,
               bbox_to_anchor=(0.5, 0.045))
    record = next((tr for tr in report.get("trials", []) if tr.get("trial_id") == trial), {})
    missing = "" if traced else "; close and phase switch need --trace"
    fig.suptitle("%s: first trial, %s" % (scenario, record.get("outcome", "?")), y=0.985)
    fig.tight_layout(rect=(0, 0.12, 1, 0.97), w_pad=1.2)
    footer(fig, report, missing)
    save(fig, out_dir, "fig_" + scenario, formats, written)


def latency_figure(out_dir, report, samples, formats, written):
    samples = sorted(v for v in samples if v > 0 and not math.isnan(v))
    if not samples:
        return
    n = len(samples)
    rank = lambda q: samples[min(n - 1, max(0, math.ceil(q * n) - 1))]  # nearest rank
    p50, p99, top = rank(0.50), rank(0.99), samples[-1]
    lo, hi = math.log10(samples[0]), math.log10(top)
    if hi - lo < 0.3:
        lo, hi = lo - 0.15, hi + 0.15
    bins = [10 ** (lo + (hi - lo) * i / 50) for i in range(51)]
    # The outer edges widened a hair: 10 ** log10(x) may round below x, and the max
    # sample must fall in the last bin, not off the histogram.
    bins[0], bins[-1] = min(bins[0], samples[0]) * 0.999, max(bins[-1], top) * 1.001
    fig, ax = plt.subplots(figsize=(4.6, 2.9))
    ax.hist(samples, bins=bins, color="0.55", edgecolor="white", linewidth=0.3,
            label="%d samples" % n)
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain = matplotlib.ticker.FuncFormatter(lambda v, _: "%g" % v)
    ax.xaxis.set_major_formatter(plain)
    ax.yaxis.set_major_formatter(plain)
    ax.set_title("end-to-end latency, %s mode" % report.get("mode", "?"))
    for value, name, color, style in ((p50, "p50", TIP, "solid"), (p99, "p99", "#ff7f0e", "dashed"),
                                      (top, "max", TARGET, "dotted")):
        ax.axvline(value, color=color, ls=style, lw=1.1, label="%s %.0f us" % (name, value))
    ax.set_xlabel("end-to-end latency, exposure to command applied [us]")
    ax.set_ylabel("frames")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    footer(fig, report, "")
    save(fig, out_dir, "latency_histogram", formats, written)


def first_trials(report):
    """Scenario -> the trial id of its first trial, in the report's order."""
    first = {}
    for tr in report.get("trials", []):
        first.setdefault(tr.get("scenario"), tr.get("trial_id"))
    return first


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir", help="tweezers-trials --out directory")
    parser.add_argument("--formats", default="svg,pdf,png", help="comma-separated (default: %(default)s)")
    args = parser.parse_args()
    formats = [f for f in args.formats.split(",") if f]
    try:
        with open(os.path.join(args.out_dir, "report.json")) as f:
            report = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("plot_trials.py: cannot read %s/report.json: %s\n" % (args.out_dir, e))
        return 1
    written = []
    for scenario, trial in first_trials(report).items():
        trace = os.path.join(args.out_dir, "trace_%s_%s.csv" % (scenario, trial))
        trajectory = os.path.join(args.out_dir, "%s_trajectory.csv" % scenario)
        path, traced = (trace, True) if os.path.exists(trace) else (trajectory, False)
        if not os.path.exists(path):
            continue
        rows = read_rows(path)
        if rows:
            scenario_figure(args.out_dir, report, scenario, rows, traced, trial, formats, written)
    latency = os.path.join(args.out_dir, "latency_us.csv")
    if os.path.exists(latency):
        latency_figure(args.out_dir, report, column(read_rows(latency), "e2e_us"), formats, written)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
