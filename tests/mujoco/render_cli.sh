#!/usr/bin/env bash
# End-to-end `finerl render`: a tiny random-agent run on Hopper, then an MP4 (if ffmpeg exists) and a PNG frame;
# plus the clear errors (no output requested, missing run folder). Usage: render_cli.sh FINERL_BINARY
set -euo pipefail
finerl="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$finerl" train --algo random --env Hopper --steps 300 --seed 1 --out "$dir/run" > "$dir/train.log"
"$finerl" render --run "$dir/run" --frame "$dir/f.png" --frame-time 0.1 --width 64 --height 48
head -c 8 "$dir/f.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a"
if command -v ffmpeg > /dev/null; then
  "$finerl" render --run "$dir/run" --out "$dir/v.mp4" --episodes 2 --width 64 --height 48
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=codec_name,nb_read_frames \
           -of csv=p=0 "$dir/v.mp4")
  [[ "$frames" == h264,* ]] || { echo "not an h264 video: $frames"; exit 1; }
  [ "${frames#h264,}" -gt 2 ] || { echo "too few frames: $frames"; exit 1; }
fi
set +e
# An explicit --frame-time after episode 1 ended (this policy falls after about 1 s of its 8 s) is an error naming
# when it ended, and leaves no partial video.
video=(); command -v ffmpeg > /dev/null && video=(--out "$dir/late.mp4")
"$finerl" render --run "$dir/run" --frame "$dir/late.png" "${video[@]}" --frame-time 7 --width 64 --height 48 \
  2> "$dir/err0"; rc0=$?
"$finerl" render --run "$dir/run" 2> "$dir/err1"; rc1=$?
"$finerl" render --run "$dir/none" --out "$dir/x.mp4" 2> "$dir/err2"; rc2=$?
set -e
[ $rc0 -eq 2 ] && grep -Eq -- "--frame-time 7 s is past the end of the episode: episode 1 ended after [0-9.]+ s" "$dir/err0"
[ ! -e "$dir/late.png" ] && [ ! -e "$dir/late.mp4" ]
[ $rc1 -eq 2 ] && grep -q -- "--out" "$dir/err1"
[ $rc2 -eq 2 ] && grep -q "not a finerl run folder" "$dir/err2"
echo "render_cli: ok"
