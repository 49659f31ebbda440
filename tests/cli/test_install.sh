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
# The Python module, where it was built: installed into the prefix's site directory, importable from there.
if [ -d "$BUILD/python/finerl" ]; then
  py=$(grep -m1 '^PYTHON_EXECUTABLE:' "$BUILD/CMakeCache.txt" | cut -d= -f2)
  site=$(find "$T/prefix" -type d -path '*/python3*/*-packages/finerl' | head -1)
  test -n "$site" || { echo "the Python module was not installed under $T/prefix" >&2; exit 1; }
  (cd "$T" && PYTHONPATH="$(dirname "$site")" "${py:-python3}" -c \
    'import finerl, os; assert os.path.dirname(finerl.__file__).startswith(os.environ["PYTHONPATH"]); e = finerl.make_env("Hopper", 3); e.reset(seed=0); print("python:", finerl.__file__)')
fi
echo "ok: installed finerl found by find_package and usable"
