// The matplotlib script of `finerl report`, embedded so that an installed finerl needs no data files. It
// reads curves.json (written by report_write.cpp) and draws, per task, mean +- 1 std learning curves against
// env steps and against physical seconds; per env with several time divisors, one figure over physical
// seconds.
#include "finerl/train/report.hpp"

namespace finerl {

const char* report_plot_script() {
  return R"PY(#!/usr/bin/python3
# Written by `finerl report`; rerun with: python3 plot.py curves.json  (Debian's python3-matplotlib)
import json, os, sys, tempfile
os.environ.setdefault("MPLCONFIGDIR", tempfile.mkdtemp(prefix="finerl-mpl-"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

def arr(xs):
    return np.array([np.nan if v is None else float(v) for v in xs], dtype=float)

def draw(ax, groups, xkey, xlabel, xscale=1.0):
    drawn = False
    for i, g in enumerate(groups):
        x = arr(g[xkey]) / xscale
        m, s = arr(g["mean"]), arr(g["std"])
        ok = np.isfinite(x) & np.isfinite(m)
        if not ok.any():
            continue
        color = "C%d" % (i % 10)
        ax.plot(x[ok], m[ok], color=color, label="%s (n=%d)" % (g["label"], g["runs"]), lw=1.6,
                marker="o" if ok.sum() < 3 else None, ms=3)
        sd = np.where(np.isfinite(s), s, 0.0)
        ax.fill_between(x[ok], (m - sd)[ok], (m + sd)[ok], color=color, alpha=0.2, lw=0)
        drawn = True
    ax.set_xlabel(xlabel)
    ax.set_ylabel("evaluation return")
    ax.grid(True, alpha=0.3)
    if drawn:
        ax.legend(fontsize=8, loc="best")
    else:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)

def steps_scale(groups):
    top = max([max([v for v in g["steps"] if v is not None] or [0]) for g in groups] or [0])
    return (1e6, "env steps [millions]") if top >= 2e5 else ((1e3, "env steps [thousands]") if top >= 2e3 else (1.0, "env steps"))

def main(path):
    base = os.path.dirname(os.path.abspath(path))
    with open(path) as f:
        data = json.load(f)
    plt.rc("font", size=10)
    for t in data["tasks"]:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
        sc, lab = steps_scale(t["groups"])
        draw(a1, t["groups"], "steps", lab, sc)
        draw(a2, t["groups"], "seconds", "physical time [s]")
        fig.suptitle(t["title"])
        fig.tight_layout()
        out = os.path.join(base, t["file"])
        os.makedirs(os.path.dirname(out), exist_ok=True)
        fig.savefig(out, dpi=100)
        plt.close(fig)
    for e in data["envs"]:
        fig, ax = plt.subplots(figsize=(7, 4))
        draw(ax, e["groups"], "seconds", "physical time [s]")
        ax.set_title(e["title"])
        fig.tight_layout()
        out = os.path.join(base, e["file"])
        os.makedirs(os.path.dirname(out), exist_ok=True)
        fig.savefig(out, dpi=100)
        plt.close(fig)

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "curves.json")
)PY";
}

}  // namespace finerl
