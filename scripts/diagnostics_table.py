#!/usr/bin/env python3
"""The diagnostics table of docs/results-acer.md ("Diagnosis"): one markdown row per run folder, from its
metrics.csv.

    scripts/diagnostics_table.py runs/acer_mujoco_diagnosis/*-s0 runs/acer_mujoco_diagnosis/*-s1

Columns: the final evaluation return (at the run's last row), then each diagnostic the ACER-family agents log
(docs/algorithms.md, "Diagnostics") as "mean / last" over the evaluation rows after the first update's row
(the row at learning_starts holds the statistics of a single update and is left out), then the wall time. A run
that has not finished is marked with its last step. Standard library only.
"""
import csv
import json
import math
import os
import sys

COLUMNS = [  # (metrics.csv column, header, show "mean / last")
    ("actor_sat_l1", "actor_sat_l1", True),
    ("critic_sat_l1", "critic_sat_l1", False),
    ("mean_oob", "mean_oob", True),
    ("action_oob", "action_oob", False),
    ("rho_mean", "rho_mean", False),
    ("d_abs", "d_abs", False),
    ("bound_penalty", "bound_penalty", False),  # logged since 2026-12-15 (ACERAC): "–" in older runs
]


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return math.nan
    return v


def row(run_dir):
    with open(os.path.join(run_dir, "metrics.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    evals = [r for r in rows if not math.isnan(number(r.get("eval_return_mean")))]
    name = os.path.basename(os.path.normpath(run_dir))
    if not evals:
        return f"| {name} (no evaluation yet) |" + " |" * (len(COLUMNS) + 2)
    last = evals[-1]
    # Rows whose statistics come from more than one update (the row at learning_starts holds a single one).
    stats = [r for r in evals if number(r.get("updates")) > 1 and not math.isnan(number(r.get("rho_mean")))]
    status_path = os.path.join(run_dir, "status.json")
    finished = False
    if os.path.exists(status_path):
        with open(status_path) as f:
            finished = json.load(f).get("state") == "finished"
    cells = [name if finished else f"{name} (not finished: step {int(number(last['env_step']))})",
             f"{number(last['eval_return_mean']):.0f}"]
    for key, _, with_last in COLUMNS:
        values = [number(r.get(key)) for r in stats]
        values = [v for v in values if not math.isnan(v)]
        if not values:
            cells.append("–")
            continue
        mean = sum(values) / len(values)
        cells.append(f"{mean:.3f} / {values[-1]:.3f}" if with_last else f"{mean:.3f}")
    cells.append(f"{number(last.get('wall_time_s')):.0f}")
    return "| " + " | ".join(cells) + " |"


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    header = ["cell", "final"] + [h + (" (mean / last)" if w else "") for _, h, w in COLUMNS] + ["wall (s)"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for d in argv[1:]:
        if not os.path.exists(os.path.join(d, "metrics.csv")):
            continue
        r = row(d)
        if r:
            print(r)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
