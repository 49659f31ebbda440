#!/usr/bin/env bash
# `finerl export`: the three formats from a trained run (the header compiles warning-free on its own, the JSON
# holds the run's sizes and bounds), and the errors, each naming the problem, leaving nothing at --out.
# Torch's Python package is optional: with it, torch.jit.load runs the TorchScript file; without, that check is
# skipped. Usage: test_cli_export.sh FINERL_BINARY CXX
set -u
FINERL="$1"
CXX="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
# expect (tests/cli/lib.sh)
source "$(dirname "$0")/lib.sh"
train() {  # train <algo> <dir> [--set ...]
  local algo="$1" dir="$2"; shift 2
  "$FINERL" train --algo "$algo" --env Pendulum --steps 300 --seed 1 --out "$dir" --set train.progress=none \
    --set train.eval_every=150 --set train.eval_episodes=1 "$@" > /dev/null ||
    { echo "FAIL: training $algo"; exit 1; }
}
train acerac "$T/acerac" --set acerac.memory_size=1000 --set acerac.learning_starts=100 \
  --set acerac.actor_hidden=[32,16] --set acerac.critic_hidden=[32,16] --set acerac.normalize_obs=true
train random "$T/random"
train td3 "$T/td3" --set td3.buffer_size=1000 --set td3.learning_starts=100 --set td3.hidden=[16,16]

# The three formats.
for f in json header torchscript; do
  if out=$("$FINERL" export --run "$T/acerac" --format $f --out "$T/p.$f" 2>&1) && [ -s "$T/p.$f" ] &&
     [[ "$out" == *"exported the acerac policy of $T/acerac (best checkpoint) as $f: 3 -> 32 -> 16 -> 1 (tanh), observation normaliser, output clip, rescaled to the env's action box"* ]]; then
    echo "ok: export --format $f"
  else echo "FAIL: export --format $f: $out"; fail=1; fi
done
if python3 - "$T/p.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["format"] == "finerl-policy" and j["version"] == 2, j["format"]
assert (j["algo"], j["env"], j["obs_dim"], j["act_dim"]) == ("acerac", "Pendulum", 3, 1)
assert [(l["in"], l["out"], l["activation"]) for l in j["layers"]] == [(3, 32, "tanh"), (32, 16, "tanh"), (16, 1, "none")]
assert len(j["layers"][0]["weight"]) == 32 and len(j["layers"][0]["weight"][0]) == 3
assert j["normalizer"]["clip"] == 10.0 and len(j["normalizer"]["mean"]) == 3
assert j["output"] == "clip" and j["action"] == {"rescale": True, "low": [-2.0], "high": [2.0]}
assert abs(j["control_period"] - 0.05) < 1e-12
assert j["obs_scale"] is None
PY
then echo "ok: the JSON holds the run's sizes, normaliser and bounds"; else echo "FAIL: JSON contents"; fail=1; fi
# The header compiles on its own with every warning as an error, in a namespace of the user's choice.
"$FINERL" export --run "$T/acerac" --format header --namespace robot::arm --out "$T/ns.hpp" > /dev/null
if printf '#include "%s"\nint main() { float o[3] = {1, 0, 0}, a[1]; robot::arm::forward(o, a); return a[0] >= -2.0f && a[0] <= 2.0f ? 0 : 1; }\n' "$T/ns.hpp" > "$T/main.cpp" &&
   "$CXX" -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror "$T/main.cpp" -o "$T/main" && "$T/main"; then
  echo "ok: the header compiles warning-free and runs"
else echo "FAIL: the header does not compile or run"; fail=1; fi
"$FINERL" export --run "$T/acerac" --format header --ar1-alpha 0.9 --ar1-std 0.3 --out "$T/ar1.hpp" > /dev/null
if grep -q "inline void behaviour(const float\* obs, float\* action, NoiseState& s) noexcept" "$T/ar1.hpp" &&
   ! grep -q "NoiseState" "$T/p.header"; then echo "ok: --ar1-* adds the behaviour policy"
else echo "FAIL: --ar1-alpha/--ar1-std"; fail=1; fi
if out=$("$FINERL" export --run "$T/acerac" --format header --ar1-from-run --out "$T/run_ar1.hpp" 2>&1) &&
   [[ "$out" == *"alpha = acerac.alpha^(1/1) = 0.5 per step, std = acerac.std = 0.4"* ]] &&
   grep -q "constexpr double kAr1Alpha = 5.0000000000000000e-01;" "$T/run_ar1.hpp"; then
  echo "ok: --ar1-from-run takes the run's alpha^(1/d) and std"
else echo "FAIL: --ar1-from-run: $out"; fail=1; fi
# Debian's python3-torch (optional): torch.jit.load runs the TorchScript file, and its actions equal a numpy forward
# over the JSON export's weights (normaliser, tanh layers, clip, rescaling) on random observations.
PY=python3; [ -x /usr/bin/python3 ] && PY=/usr/bin/python3
if "$PY" -c "import torch" 2> /dev/null; then
  if "$PY" - "$T/p.torchscript" "$T/p.json" <<'PYCODE'
import json, sys
import numpy as np, torch
m = torch.jit.load(sys.argv[1])
j = json.load(open(sys.argv[2]))
rng = np.random.default_rng(0)
obs = rng.normal(size=(64, 3)).astype(np.float32) * 3
a = m(torch.from_numpy(obs)).detach().numpy()
assert a.shape == (64, 1) and a.dtype == np.float32, (a.shape, a.dtype)
n = j["normalizer"]
x = np.clip((obs.astype(np.float64) - np.array(n["mean"])) / np.sqrt(np.array(n["var"]) + n["eps"]), -n["clip"], n["clip"])
for l in j["layers"]:
    x = x @ np.array(l["weight"], dtype=np.float64).T + np.array(l["bias"])
    if l["activation"] == "tanh": x = np.tanh(x)
x = np.clip(x, -1, 1)
lo, hi = np.array(j["action"]["low"]), np.array(j["action"]["high"])
ref = lo + (x + 1) / 2 * (hi - lo)
err = float(np.abs(a - ref).max())
assert err < 1e-5, err
print("max |torch.jit - numpy| =", err)
PYCODE
  then echo "ok: torch.jit.load runs the TorchScript policy and equals the JSON weights' forward"
  else echo "FAIL: torch.jit.load"; fail=1; fi
else
  echo "skip: Python torch is not installed (torch.jit.load check)"
fi

# Errors name the problem and write nothing.
expect 2 "'$T/none' is not a finerl run folder (no config.yaml)" -- \
  "$FINERL" export --run "$T/none" --format json --out "$T/e.json"
expect 2 "has a 'random' agent, whose policy cannot be exported" -- \
  "$FINERL" export --run "$T/random" --format header --out "$T/e.hpp"
expect 2 "--ar1-alpha applies to --format header only, not --format json" -- \
  "$FINERL" export --run "$T/acerac" --format json --ar1-alpha 0.5 --out "$T/e.json"
expect 2 "--ar1-alpha and --ar1-std go together" -- \
  "$FINERL" export --run "$T/acerac" --format header --ar1-alpha 0.5 --out "$T/e.hpp"
expect 2 "--ar1-alpha = 1 is out of range: must be in [0, 1)" -- \
  "$FINERL" export --run "$T/acerac" --format header --ar1-alpha 1 --ar1-std 0.2 --out "$T/e.hpp"
expect 2 "--ar1-from-run needs an acerac or acerac2020 run (AR(1) behaviour noise), not 'td3'" -- \
  "$FINERL" export --run "$T/td3" --format header --ar1-from-run --out "$T/e.hpp"
expect 2 "--ar1-from-run takes alpha and std from the run: give it or --ar1-alpha/--ar1-std, not both" -- \
  "$FINERL" export --run "$T/acerac" --format header --ar1-from-run --ar1-alpha 0.5 --ar1-std 0.1 --out "$T/e.hpp"
expect 2 "--namespace 'my-policy' is not a C++ namespace name" -- \
  "$FINERL" export --run "$T/acerac" --format header --namespace my-policy --out "$T/e.hpp"
expect 2 "--out $T/no/p.json: folder $T/no does not exist" -- \
  "$FINERL" export --run "$T/acerac" --format json --out "$T/no/p.json"
expect 2 "--format: onnx not in {torchscript,header,json}" -- \
  "$FINERL" export --run "$T/acerac" --format onnx --out "$T/e.onnx"
train acer "$T/raw" --set acer.memory_size=500 --set env.rescale_actions=false
expect 2 "has env.rescale_actions = false and the action box Box(1, [-2, 2]): the exported policy clips to [-1, 1]" -- \
  "$FINERL" export --run "$T/raw" --format json --out "$T/e.json"
"$FINERL" train --algo acer --env Hopper --steps 200 --seed 1 --out "$T/velscale" --set train.progress=none \
  --set train.eval_every=100 --set train.eval_episodes=1 --set acer.memory_size=500 --set env.velocity_scale=0.1 \
  > /dev/null || { echo "FAIL: training with env.velocity_scale"; exit 1; }
# env.velocity_scale is folded into the export: the policy takes Hopper's raw observation (docs/deploy.md).
if out=$("$FINERL" export --run "$T/velscale" --format json --out "$T/vs.json" 2>&1) &&
   [[ "$out" == *"the env's observation scaling"* ]] &&
   "$FINERL" export --run "$T/velscale" --format torchscript --out "$T/vs.pt" > /dev/null &&
   "$FINERL" export --run "$T/velscale" --format header --out "$T/vs.hpp" > /dev/null &&
   grep -q "constexpr double kObsScale\[11\]" "$T/vs.hpp" &&
   printf '#include "%s"\nint main() { float o[11] = {}, a[3]; finerl_policy::forward(o, a); return 0; }\n' "$T/vs.hpp" > "$T/vs.cpp" &&
   "$CXX" -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror "$T/vs.cpp" -o "$T/vs" && "$T/vs" &&
   python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))["obs_scale"]; assert s == [1.0] * 5 + [0.1] * 6, s' "$T/vs.json"; then
  echo "ok: a run trained with env.velocity_scale exports its observation scaling"
else echo "FAIL: export of a velocity_scale run (json, torchscript or header; json said: $out)"; fail=1; fi
cp -r "$T/acerac" "$T/nockpt" && rm -f "$T/nockpt/checkpoints/"*.ckpt
expect 1 "run '$T/nockpt' has no checkpoint ($T/nockpt/checkpoints/latest.ckpt)" -- \
  "$FINERL" export --run "$T/nockpt" --format json --out "$T/e.json"
if ls "$T"/e.* > /dev/null 2>&1; then echo "FAIL: a failed export left $(ls "$T"/e.*)"; fail=1
else echo "ok: failed exports wrote nothing"; fi
exit $fail
