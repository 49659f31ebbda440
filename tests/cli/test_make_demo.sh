#!/usr/bin/env bash
# `make demo` prints no make "Entering/Leaving directory" noise, builds only the CLI, and ends with its time.
# Hermetic: a stub `cmake` on PATH recurses into sub-makes the way `cmake --build` does with the Makefile
# generator, and a stub build folder holds a stub `finerl`, so no real build or training runs (about 1 s).
# Usage: test_make_demo.sh SOURCE_DIR
set -u
src="$1"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/bin" "$T/build/apps/finerl"
touch "$T/build/CMakeCache.txt"
cat > "$T/inner.mk" <<'EOF'
all:
	@$(MAKE) -f $(INNER) -C $(DIR) leaf
leaf:
	@echo "[100%] Built target finerl"
EOF
cat > "$T/bin/cmake" <<EOF
#!/usr/bin/env bash
echo "\$*" >> "$T/cmake.args"
exec make -f "$T/inner.mk" INNER="$T/inner.mk" DIR="$T/build" -C "$T/build"
EOF
cat > "$T/build/apps/finerl/finerl" <<'EOF'
#!/usr/bin/env bash
echo "finerl $1"
EOF
chmod +x "$T/bin/cmake" "$T/build/apps/finerl/finerl"
out=$(cd "$src" && env -u MAKELEVEL -u MAKEFLAGS -u MFLAGS PATH="$T/bin:$PATH" \
      make demo BUILD="$T/build" DEMO_OUT="$T/demo" 2>&1); rc=$?
echo "$out"
fail=0
[ "$rc" = 0 ] || { echo "FAIL: make demo rc=$rc"; fail=1; }
if grep -Eq "(Entering|Leaving) directory" <<< "$out"; then echo "FAIL: make printed directory lines"; fail=1; fi
grep -q -- "--build $T/build -j[0-9]* --target finerl" "$T/cmake.args" ||
  { echo "FAIL: the demo does not build just the finerl target: $(cat "$T/cmake.args")"; fail=1; }
grep -q "^== finerl demo: ACERAC on Pendulum" <<< "$out" || { echo "FAIL: no demo header"; fail=1; }
grep -Eq "^== demo done in [0-9]+ min [0-9]+ s:" <<< "$out" || { echo "FAIL: the demo does not report its time"; fail=1; }
[ "$(grep -c . <<< "$out")" -le 15 ] || { echo "FAIL: $(grep -c . <<< "$out") lines of output"; fail=1; }
[ $fail = 0 ] && echo "make demo: ok"
exit $fail
