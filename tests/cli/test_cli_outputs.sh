#!/usr/bin/env bash
# What `finerl eval`, `render`, `report` and `list` print and refuse: help shows every default, `list envs`
# describes each env, eval and render print returns alike, render and report check their outputs (and
# report its interpreter) before doing any work. Usage: test_cli_outputs.sh FINERL_BINARY
set -u
FINERL="$1"
T=$(mktemp -d)
trap 'chmod -R u+w "$T"; rm -rf "$T"' EXIT
fail=0
# expect (tests/cli/lib.sh)
source "$(dirname "$0")/lib.sh"
"$FINERL" train --algo random --env Pendulum --steps 400 --seed 3 --out "$T/run" --set train.progress=none \
  --set train.eval_every=200 > /dev/null || { echo "FAIL: reference run"; exit 1; }

# --help of eval, render, report shows the defaults.
help_has() {  # help_has <subcommand> <option> <default shown>
  local line
  line=$("$FINERL" "$1" --help | grep -E -A1 -- "^ +$2[ ,]" | tr -s ' \n' ' ')
  if [[ "$line" != *"[default: $3]"* ]]; then echo "FAIL: '$1 --help' shows no [default: $3] for $2: $line"; fail=1
  else echo "ok: $1 --help: $2 ... [default: $3]"; fi
}
help_has eval --episodes 10; help_has eval --checkpoint best; help_has eval --seed 12345
help_has render --episodes 1; help_has render --checkpoint best; help_has render --frame-time 1
help_has render --width 480; help_has render --height 360; help_has render --fps 30; help_has render --seed 12345
help_has render --out none; help_has render --frame none
help_has report --title "finerl report"; help_has report --python "/usr/bin/python3 if it exists, else python3 on PATH"
help_has report --no-plots off

# finerl list envs: one line per env, its name and a description ending in its spec.
envs=$("$FINERL" list envs)
for e in Ant HalfCheetah Hopper Pendulum Walker2d Drawbridge PendulumHAC Platforms PlatformsFixed UR5Reacher; do
  if grep -Eq "^$e +[^ ].*; obs [0-9]+, act [0-9]+, dt [0-9.]+ s, [0-9]+ steps \((Gymnasium|ASRD) [A-Za-z0-9]+-v[0-9]\)$" <<< "$envs"; then
    echo "ok: list envs describes $e"
  else echo "FAIL: list envs has no description line for $e: $envs"; fail=1; fi
done
[ "$(grep -c . <<< "$envs")" = 10 ] || { echo "FAIL: list envs: $envs"; fail=1; }

# eval and render print returns with the same precision (two decimals).
two_dp='^returns: \[-?[0-9]+\.[0-9]{2}(, -?[0-9]+\.[0-9]{2})*\]$'
"$FINERL" eval --run "$T/run" --episodes 2 > "$T/eval.out" 2>&1 || { echo "FAIL: eval"; fail=1; }
grep -Eq "$two_dp" "$T/eval.out" || { echo "FAIL: eval returns: $(cat "$T/eval.out")"; fail=1; }
if command -v ffmpeg > /dev/null; then
  "$FINERL" render --run "$T/run" --out "$T/v.mp4" --width 32 --height 32 --fps 5 > "$T/render.out" 2>&1 ||
    { echo "FAIL: render: $(cat "$T/render.out")"; fail=1; }
  if grep -Eq "$two_dp" "$T/render.out"; then echo "ok: eval and render print returns with 2 decimals"
  else echo "FAIL: render returns: $(cat "$T/render.out")"; fail=1; fi
fi

# render: --frame-time past the episode's end is an error naming its length, before any rendering.
expect 2 "--frame-time 12 s is past the end of the episode: Pendulum episodes last 10 s (200 steps of 0.05 s)" -- \
  "$FINERL" render --run "$T/run" --frame "$T/f.png" --frame-time 12
[ -e "$T/f.png" ] && { echo "FAIL: render wrote $T/f.png"; fail=1; }
expect 0 "" -- "$FINERL" render --run "$T/run" --frame "$T/f.png" --frame-time 10 --width 32 --height 32
[ -s "$T/f.png" ] || { echo "FAIL: no frame at the episode's last step"; fail=1; }
# An episode that ends sooner (here: a 10-step limit, 0.5 s): an explicit time is an error naming when it ended,
# the default takes the last frame and says so.
"$FINERL" train --algo random --env Pendulum --steps 40 --out "$T/short" --set train.progress=none \
  --set env.max_episode_steps=10 > /dev/null || { echo "FAIL: short run"; fail=1; }
expect 2 "--frame-time 1 s is past the end of the episode: Pendulum episodes last 0.5 s (10 steps of 0.05 s)" -- \
  "$FINERL" render --run "$T/short" --frame "$T/s.png" --frame-time 1
out=$("$FINERL" render --run "$T/short" --frame "$T/s.png" --width 32 --height 32 2>&1)
if [[ "$out" == *"episode 1 ended after 0.5 s (10 steps), before 1 s: its last frame"* ]] && [ -s "$T/s.png" ]; then
  echo "ok: the default --frame-time takes the last frame of a shorter episode and says so"
else echo "FAIL: default frame time on a short episode: $out"; fail=1; fi
# An output that cannot be written is refused first: before the run folder is even looked at.
mkdir -p "$T/ro"; chmod a-w "$T/ro"
ro="$T/ro"; [ -w "$ro" ] && ro=/proc/self  # root writes anywhere on disk; nobody creates files in /proc
expect 1 "--frame $ro/f.png: cannot write in $ro" -- "$FINERL" render --run "$T/nowhere" --frame "$ro/f.png"
expect 1 "--out $ro/v.mp4: cannot write in $ro" -- "$FINERL" render --run "$T/run" --out "$ro/v.mp4"
# The writability probe leaves nothing behind when the command fails later.
expect 2 "nowhere" -- "$FINERL" render --run "$T/nowhere" --frame "$T/probe.png" --out "$T/probe.mp4"
[ -e "$T/probe.png" ] || [ -e "$T/probe.mp4" ] && { echo "FAIL: a failed render left a file"; fail=1; }

# finerl report: a missing --python is an error naming it; --out must not be (inside) a run folder; nothing is
# written in either case.
expect 2 "--python $T/no/python3: no such file" -- "$FINERL" report --runs "$T/run" --out "$T/rep" --python "$T/no/python3"
[ -e "$T/rep" ] && { echo "FAIL: report with a missing --python wrote $T/rep"; fail=1; }
expect 2 "--python no-such-python3: not found on PATH" -- "$FINERL" report --runs "$T/run" --out "$T/rep" --python no-such-python3
expect 2 "$T/run is a run folder (it holds config.yaml)" -- "$FINERL" report --runs "$T/run" --out "$T/run/report"
expect 2 "$T/run is a run folder" -- "$FINERL" report --runs "$T/run" --out "$T/run/a/b"
[ -e "$T/run/report" ] || [ -e "$T/run/a" ] && { echo "FAIL: a report inside a run folder was written"; fail=1; }
expect 0 "" -- "$FINERL" report --runs "$T/run" --out "$T/rep" --no-plots
[ -s "$T/rep/report.md" ] || { echo "FAIL: no report"; fail=1; }

# scripts/archive-runs.sh keeps what a report needs and nothing else: the report of the archive has the same
# results table as the report of the runs themselves.
ARCHIVE="$(dirname "$0")/../../scripts/archive-runs.sh"
mkdir -p "$T/grid" && cp -r "$T/run" "$T/grid/Pendulum-d1-random-s3"
echo "copied from another plan" > "$T/grid/Pendulum-d1-random-s3/notes.txt"
# A stopped run is not archived (it resumes only from its checkpoint).
cp -r "$T/run" "$T/grid/Pendulum-d1-random-s4"
sed -i 's/"finished"/"interrupted"/' "$T/grid/Pendulum-d1-random-s4/status.json"
out=$(bash "$ARCHIVE" "$T/grid" "$T/arch" 2>&1)
want="skipped Pendulum-d1-random-s4 (interrupted: not finished)"$'\n'"archived 1 runs from $T/grid into $T/arch"
[[ "$out" == "$want" ]] || { echo "FAIL: archive-runs.sh: $out"; fail=1; }
[ -e "$T/arch/Pendulum-d1-random-s4" ] && { echo "FAIL: a stopped run was archived"; fail=1; }
rm -r "$T/grid/Pendulum-d1-random-s4"
a="$T/arch/Pendulum-d1-random-s3"
for f in config.yaml metrics.csv status.json notes.txt; do
  cmp -s "$T/grid/Pendulum-d1-random-s3/$f" "$a/$f" || { echo "FAIL: archive lacks or changed $f"; fail=1; }
done
left=$(cd "$a" && ls | tr '\n' ' ')
[[ "$left" == "config.yaml metrics.csv notes.txt status.json " ]] || { echo "FAIL: archive holds more: $left"; fail=1; }
expect 0 "" -- "$FINERL" report --runs "$T/grid" --out "$T/rep-runs" --no-plots
expect 0 "" -- "$FINERL" report --runs "$T/arch" --out "$T/rep-arch" --no-plots
if cmp -s "$T/rep-runs/results.csv" "$T/rep-arch/results.csv"; then echo "ok: the archive's report equals the runs' report"
else echo "FAIL: the archive's results.csv differs"; diff "$T/rep-runs/results.csv" "$T/rep-arch/results.csv"; fail=1; fi
expect 2 "usage:" -- bash "$ARCHIVE" "$T/grid"
expect 2 "$T/nowhere is not a folder" -- bash "$ARCHIVE" "$T/nowhere" "$T/arch2"
exit $fail
