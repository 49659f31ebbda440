#!/usr/bin/env bash
# Copies the evidence of finished (or failed) runs (config.yaml, metrics.csv, status.json, notes.txt) from a
# grid's output folder into an archive folder, without checkpoints, logs or videos: a few kB per run, small
# enough to commit, and enough for `finerl report --runs ARCHIVE` to rebuild every table and figure
# (docs/reproduce.md, "Archived evidence").
#
#   scripts/archive-runs.sh runs/acer_family_mujoco_presets results/acer_family_mujoco_presets
#
# A run folder is any folder under SRC with a config.yaml and a metrics.csv; its path below SRC is kept. Only
# runs whose status.json says finished or failed are archived (a failed run is evidence too); a running or
# stopped run is listed as skipped: it can only be resumed from its checkpoint, which the archive lacks.
# Copying again overwrites the archived files of a run with its current ones.
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: $0 SRC_RUNS_DIR DEST_ARCHIVE_DIR" >&2
  exit 2
fi
src=${1%/}
dest=${2%/}
if [[ ! -d $src ]]; then
  echo "$0: $src is not a folder" >&2
  exit 2
fi
count=0
while IFS= read -r -d '' cfg; do
  run=$(dirname "$cfg")
  [[ -f $run/metrics.csv ]] || continue
  state=$(sed -n 's/.*"state": *"\([a-z]*\)".*/\1/p' "$run/status.json" 2>/dev/null | head -n 1)
  if [[ $state != finished && $state != failed ]]; then
    echo "skipped ${run#"$src"/} (${state:-no status.json}: not finished)"
    continue
  fi
  rel=${run#"$src"}
  rel=${rel#/}
  out=$dest/$rel
  mkdir -p "$out"
  for f in config.yaml metrics.csv status.json notes.txt; do
    if [[ -f $run/$f ]]; then
      cp "$run/$f" "$out/$f.tmp"
      mv "$out/$f.tmp" "$out/$f"
    fi
  done
  count=$((count + 1))
done < <(find "$src" -name config.yaml -not -path '*/checkpoints/*' -print0 | sort -z)
echo "archived $count runs from $src into $dest"
