// The matplotlib script of `finerl report`, embedded so that an installed finerl needs no data files. It
// reads curves.json (written by report_write.cpp) and draws, per task, mean +- 1 std learning curves against
// env steps and against physical seconds; per env with several time divisors, one figure over physical
// seconds. Each figure has one legend, below its axes.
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
import numpy as np

DPI = 100
PAD = 0.1  # inches around the saved image

def arr(xs):
    return np.array([np.nan if v is None else float(v) for v in xs], dtype=float)

def wrap(label, width=60):
    return "\n".join(textwrap.wrap(label, width)) or label

def draw(ax, groups, xkey, xlabel, xscale=1.0):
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
    ax.set_ylabel("evaluation return")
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
