# Shared by the CLI test scripts (sourced): the `expect` check and the failure flag.
# Each script sets `fail=0` before its checks and exits with `exit $fail`.

# expect <exit code> <substring of stderr> -- command...
# Runs the command, checks its exit code and that stderr contains the text. With EXPECT_ONE_LINE=1 a failing
# command must also print exactly one line (finerl's errors are one message, no trace).
expect() {
  local code="$1" text="$2"; shift 3
  local out rc
  out=$("$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" != "$code" ] || [[ "$out" != *"$text"* ]]; then
    echo "FAIL: $* -> rc=$rc (want $code), stderr: $out (want '$text')"; fail=1
  else
    echo "ok: $* -> $rc: $(echo "$out" | head -n 1)"
  fi
  if [ "${EXPECT_ONE_LINE:-0}" = 1 ] && [ "$code" != 0 ] && [ "$(echo "$out" | grep -c .)" -gt 1 ]; then
    echo "FAIL: more than one line of error output: $out"; fail=1
  fi
}
