#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and builds + runs a find_package(finerl) consumer against it.
set -euo pipefail
BUILD="$1"; SRC="$2"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cmake --install "$BUILD" --prefix "$T/prefix" >/dev/null
test -x "$T/prefix/bin/finerl"
cmake -S "$SRC" -B "$T/build" -DCMAKE_PREFIX_PATH="$T/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$T/build" -j2 >/dev/null
"$T/build/consumer"
presets=$("$T/prefix/bin/finerl" list presets)  # not piped into grep -q: SIGPIPE under pipefail
grep -q acerac/tnnls <<<"$presets"
echo "ok: installed finerl found by find_package and usable"
