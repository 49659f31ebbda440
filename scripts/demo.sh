#!/usr/bin/env bash
# `make demo`: trains ACERAC on Pendulum (about 5 minutes on 2 cores), then writes the run's learning curve + table
# (finerl report) and a video of the learned deterministic policy (finerl render).
set -euo pipefail
BUILD="${1:-build}"
FINERL="$BUILD/apps/finerl/finerl"
OUT="${DEMO_OUT:-demo}"
STEPS="${DEMO_STEPS:-30000}"
mkdir -p "$OUT"
echo "== finerl demo: ACERAC on Pendulum, $STEPS steps (run folder $OUT/run)"
"$FINERL" train --algo acerac --env Pendulum --preset acerac/pendulum --steps "$STEPS" --seed 0 --threads 2 \
  --out "$OUT/run" --force
"$FINERL" eval --run "$OUT/run" --episodes 10
"$FINERL" report --runs "$OUT/run" --out "$OUT/report"
"$FINERL" render --run "$OUT/run" --out "$OUT/pendulum.mp4" --frame "$OUT/pendulum.png" --episodes 2
echo "== demo done:"
echo "   curve + table: $OUT/report/report.md"
echo "   video:         $OUT/pendulum.mp4 (first frame $OUT/pendulum.png)"
