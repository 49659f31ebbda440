#!/usr/bin/env bash
# `make demo`: trains ACERAC on Pendulum (2-3 minutes on 2 cores once finerl is built), then writes the run's
# learning curve + table (finerl report) and a video of the learned deterministic policy (finerl render).
# DEMO_STEPS (default 30000) and DEMO_OUT (default demo) change the budget and the output folder.
set -euo pipefail
BUILD="${1:-build}"
FINERL="$BUILD/apps/finerl/finerl"
OUT="${DEMO_OUT:-demo}"
STEPS="${DEMO_STEPS:-30000}"
mkdir -p "$OUT"
start=$SECONDS
echo "== finerl demo: ACERAC on Pendulum, $STEPS steps (run folder $OUT/run)"
"$FINERL" train --algo acerac --env Pendulum --preset acerac/pendulum --steps "$STEPS" --seed 0 --threads 2 \
  --out "$OUT/run" --force
"$FINERL" eval --run "$OUT/run" --episodes 10
"$FINERL" report --runs "$OUT/run" --out "$OUT/report"
"$FINERL" render --run "$OUT/run" --out "$OUT/pendulum.mp4" --frame "$OUT/pendulum.png" --episodes 2
echo "== demo done in $(( (SECONDS - start) / 60 )) min $(( (SECONDS - start) % 60 )) s:"
echo "   curve + table: $OUT/report/report.md"
echo "   video:         $OUT/pendulum.mp4 (frame at 1 s: $OUT/pendulum.png)"
