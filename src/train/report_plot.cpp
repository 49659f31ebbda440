// The matplotlib script of `finerl report`, embedded so that an installed finerl needs no data files. It
// reads curves.json (written by report_write.cpp) and draws, per task, mean +- 1 std learning curves against
// env steps and against physical seconds; per env with several time divisors, one figure over physical
// seconds and one of the final return and AULC against d. Goal tasks, where curves.json has them: per env
// the success rate and the level-0 subgoal reachability thresholds (SRD) over env steps, per group the
// histogram of the HL actions' distances per third of training (Fig. 5 of "Subgoal Reachability in Goal
// Conditioned Hierarchical Reinforcement Learning"). Each figure has one legend, below its axes.
#include "finerl/train/report.hpp"

namespace finerl {

const char* report_plot_script() {
  return R"PY(#!/usr/bin/python3
# Written by `finerl report`; rerun with: python3 plot.py curves.json  (Debian's python3-matplotlib)
# --layout FILE: also write where each figure's axes and legend are (pixels; the report tests check that the
# legend covers no axes and lies inside the saved image).
import json, os, sys, tempfile, textwrap
os.environ.setdefault("MPLCONFIGDIR", tempfile.mkdtemp(prefix="finerl-mpl-"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.ticker import NullLocator
import numpy as np

DPI = 100
PAD = 0.1  # inches around the saved image

def arr(xs):
    return np.array([np.nan if v is None else float(v) for v in xs], dtype=float)

def wrap(label, width=60):
    return "\n".join(textwrap.wrap(label, width)) or label

def draw(ax, groups, xkey, xlabel, xscale=1.0, ylabel="evaluation return"):
    drawn = False
    for i, g in enumerate(groups):
        x = arr(g[xkey]) / xscale
        m, s = arr(g["mean"]), arr(g["std"])
        ok = np.isfinite(x) & np.isfinite(m)
        if not ok.any():
            continue
        color = "C%d" % (i % 10)
        ax.plot(x[ok], m[ok], color=color, label=wrap("%s (n=%d)" % (g["label"], g["runs"])), lw=1.6,
                marker="o" if ok.sum() < 3 else None, ms=3)
        sd = np.where(np.isfinite(s), s, 0.0)
        ax.fill_between(x[ok], (m - sd)[ok], (m + sd)[ok], color=color, alpha=0.2, lw=0)
        drawn = True
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if not drawn:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)

def box(b):
    return [float(b.x0), float(b.y0), float(b.x1), float(b.y1)]

def finish(fig, axes, base, rel, layout):
    """One legend for the whole figure, below the axes (it never covers a curve); the saved image grows to
    hold it (bbox_inches="tight")."""
    fig.tight_layout()
    entries = {}
    for ax in axes:
        for h, l in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(l, h)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    legend = None
    if entries:
        to_fig = fig.transFigure.inverted()
        bottom = min(ax.get_tightbbox(renderer).transformed(to_fig).y0 for ax in axes)
        longest = max(len(line) for l in entries for line in l.split("\n"))
        ncol = max(1, min(len(entries), int(fig.get_figwidth() * 12 // (longest + 8))))
        legend = fig.legend(list(entries.values()), list(entries.keys()), loc="upper center",
                            bbox_to_anchor=(0.5, bottom - 0.01), ncol=ncol, fontsize=8, frameon=False)
    out = os.path.join(base, rel)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fig.savefig(out, dpi=DPI, bbox_inches="tight", pad_inches=PAD)
    if layout is not None:
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        saved = fig.get_tightbbox(renderer).padded(PAD)
        layout[rel] = {
            "figure": [v * DPI for v in box(saved)],
            "axes": [box(ax.get_tightbbox(renderer)) for ax in axes],
            "legend": box(legend.get_window_extent(renderer)) if legend is not None else None,
        }
    plt.close(fig)

def steps_scale(groups):
    top = max([max([v for v in g["steps"] if v is not None] or [0]) for g in groups] or [0])
    return (1e6, "env steps [millions]") if top >= 2e5 else ((1e3, "env steps [thousands]") if top >= 2e3 else (1.0, "env steps"))

def draw_over_steps(e, base, layout, ylabel, log_if_wide=False, ylim=None):
    """Success rate or SRD of one env: mean +- 1 std over seeds against env steps."""
    fig, ax = plt.subplots(figsize=(7, 4), dpi=DPI)
    sc, lab = steps_scale(e["groups"])
    draw(ax, e["groups"], "steps", lab, sc, ylabel=ylabel)
    if log_if_wide:
        vals = np.concatenate([arr(g["mean"]) for g in e["groups"]] or [np.array([])])
        vals = vals[np.isfinite(vals)]
        if vals.size and vals.min() > 0 and vals.max() / vals.min() >= 100:
            ax.set_yscale("log")
    if ylim is not None:
        ax.set_ylim(*ylim)
    ax.set_title(e["title"])
    finish(fig, [ax], base, e["file"], layout)

def draw_dist(h, base, layout):
    """Fig. 5 of the ASRD paper: per third of training, how many HL actions ended at a distance
    ||g - f(s_end)|| / ||eps_task|| in each bin. Bin k spans [k - 9, k - 8] on the log2 axis; the first
    bin (from 0) and the last (to infinity) are drawn one unit wide, the axis labels say where they end."""
    fig, ax = plt.subplots(figsize=(9, 4), dpi=DPI)
    nb, lo = len(h["bins"]), -(len(h["bins"]) // 2)
    thirds = h["thirds"]
    w = 0.9 / max(1, len(thirds))
    total = 0.0
    for i, t in enumerate(thirds):
        c = arr(t["counts"])
        c = np.where(np.isfinite(c), c, 0.0)
        total += c.sum()
        x = lo + np.arange(nb) + 0.05 + w * (i + 0.5)
        ax.bar(x, c, width=w, color="C%d" % i, label="%s (%.0f HL actions)" % (t["label"], c.sum()))
    ax.axvline(0.0, color="0.3", ls="--", lw=1, label="distance = ‖ε_task‖")
    edges = np.arange(lo, lo + nb + 1)
    ax.set_xticks(edges)
    ax.set_xticklabels(["0"] + ["$2^{%d}$" % e for e in edges[1:-1]] + ["∞"], fontsize=8)
    ax.set_xlim(lo, lo + nb)
    ax.set_xlabel("‖g − f(s_end)‖ / ‖ε_task‖  (log2 axis, bins between the labelled edges)")
    ax.set_ylabel("HL actions (sum over seeds)")
    ax.grid(True, axis="y", alpha=0.3)
    if total <= 0:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
    ax.set_title(h["title"])
    finish(fig, [ax], base, h["file"], layout)

def seeds(runs):
    lo, hi = min(runs), max(runs)
    return "n=%d" % lo if lo == hi else "n=%d–%d" % (lo, hi)

def draw_vs_d(v, base, layout):
    """Final return (left) and AULC (right) against the time divisor d: per group, mean +- 1 std over seeds
    at each divisor it was run at, as error bars; d on a log axis with a tick at each divisor present. A
    missing value (no run has it) is left out, not drawn as 0."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), dpi=DPI)
    ds = sorted({int(d) for g in v["groups"] for d in g["d"]})
    panels = (("final", "final return"), ("aulc", "AULC (mean return over training)"))
    for ax, (key, ylabel) in zip(axes, panels):
        drawn = False
        for i, g in enumerate(v["groups"]):
            x, m, s = arr(g["d"]), arr(g[key + "_mean"]), arr(g[key + "_std"])
            ok = np.isfinite(x) & np.isfinite(m)
            if not ok.any():
                continue
            sd = np.where(np.isfinite(s), s, 0.0)
            ax.errorbar(x[ok], m[ok], yerr=sd[ok], color="C%d" % (i % 10), lw=1.6, marker="o", ms=4,
                        capsize=3, label=wrap("%s (%s)" % (g["label"], seeds(g["runs"]))))
            drawn = True
        ax.set_xscale("log")
        if ds:
            ax.set_xlim(ds[0] / 1.25, ds[-1] * 1.25)
        ax.set_xticks(ds)
        ax.set_xticklabels([str(d) for d in ds])
        ax.xaxis.set_minor_locator(NullLocator())
        ax.set_xlabel("time divisor d (log axis)")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if not drawn:
            ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
    fig.suptitle(v["title"])
    finish(fig, list(axes), base, v["file"], layout)

def main(path, layout_path=None):
    base = os.path.dirname(os.path.abspath(path))
    with open(path) as f:
        data = json.load(f)
    layout = {} if layout_path else None
    plt.rc("font", size=10)
    for t in data["tasks"]:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4), dpi=DPI)
        sc, lab = steps_scale(t["groups"])
        draw(a1, t["groups"], "steps", lab, sc)
        draw(a2, t["groups"], "seconds", "physical time [s]")
        fig.suptitle(t["title"])
        finish(fig, [a1, a2], base, t["file"], layout)
    for e in data["envs"]:
        fig, ax = plt.subplots(figsize=(7, 4), dpi=DPI)
        draw(ax, e["groups"], "seconds", "physical time [s]")
        ax.set_title(e["title"])
        finish(fig, [ax], base, e["file"], layout)
    for v in data.get("vs_d", []):
        draw_vs_d(v, base, layout)
    for e in data.get("success", []):
        draw_over_steps(e, base, layout, "evaluation success rate", ylim=(-0.03, 1.03))
    for e in data.get("srd", []):
        draw_over_steps(e, base, layout, "SRD threshold ε (level 0)", log_if_wide=True)
    for h in data.get("dist", []):
        draw_dist(h, base, layout)
    if layout_path:
        with open(layout_path, "w") as f:
            json.dump(layout, f, indent=1)

if __name__ == "__main__":
    args = sys.argv[1:]
    layout_path = None
    if "--layout" in args:
        i = args.index("--layout")
        layout_path = args[i + 1]
        del args[i:i + 2]
    main(args[0] if args else "curves.json", layout_path)
)PY";
}

}  // namespace finerl
