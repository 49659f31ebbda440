#pragma once
// The papers' test protocol: N episodes with the deterministic policy A(s) (no noise, no sustain) on an env
// instance of its own, each reset from a seed of the caller's evaluation stream, each begun with
// agent.on_test_episode_start() and ended at the env's terminated/truncated or when agent.observe_test(),
// called after every step, returns true (algo/agent.hpp). Also measures action
// smoothness (mean ||a_t - a_{t-1}||^2 and the share of spectral energy above a cutoff, train/smoothness.hpp)
// and the success rate for tasks whose info() reports a "success" term.
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"

namespace finerl {

struct EvalResult {
  double return_mean = 0, return_std = 0, length_mean = 0;
  double success_rate = 0;  // NaN when the task has no success notion
  double smoothness = 0, hf_share = 0;
  std::vector<double> returns;
};

// `actions_scratch` is reused between calls (no allocation once it has grown to an episode's length).
EvalResult evaluate_policy(Env& env, Agent& agent, int episodes, Rng& seeds, double hf_cutoff_hz,
                           std::vector<float>& actions_scratch);

// Default cutoff: a quarter of the Nyquist frequency of the BASE control period (dt * d), so that the metric
// is comparable across time divisors.
double default_hf_cutoff_hz(const EnvSpec& spec);

}  // namespace finerl
