#include "finerl/train/evaluate.hpp"

#include <algorithm>
#include <cmath>

#include "finerl/train/smoothness.hpp"

namespace finerl {

double default_hf_cutoff_hz(const EnvSpec& spec) {
  return 1.0 / (8.0 * spec.dt * std::max(1, spec.time_divisor));
}

EvalResult evaluate_policy(Env& env, Agent& agent, int episodes, Rng& seeds, double hf_cutoff_hz,
                           std::vector<float>& actions) {
  EvalResult res;
  const size_t dim = env.spec().action.dim();
  std::vector<float> action(dim), obs(env.spec().observation.dim());
  double len_sum = 0, smooth_sum = 0, hf_sum = 0;
  int successes = 0, success_known = 0;
  for (int e = 0; e < episodes; ++e) {
    const auto first = env.reset(seeds.next_u64());
    std::copy(first.begin(), first.end(), obs.begin());
    actions.clear();
    double ret = 0.0;
    int len = 0;
    bool success = false, has_success = false;
    agent.on_test_episode_start();
    while (true) {
      agent.act(obs, /*explore=*/false, action);
      actions.insert(actions.end(), action.begin(), action.end());
      const StepResult r = env.step(action);
      ret += r.reward;
      ++len;
      std::copy(r.obs.begin(), r.obs.end(), obs.begin());
      for (const auto& term : env.info()) {
        if (term.name == "success") {
          has_success = true;
          success = success || term.value > 0.5;
        }
      }
      // After every step, also the last: the agent may end the episode itself (a hierarchy's test-time
      // controller whose top level spent its subgoal budget).
      const bool agent_ended = agent.observe_test(obs, r.terminated, r.truncated);
      if (r.terminated || r.truncated || agent_ended) break;
    }
    res.returns.push_back(ret);
    len_sum += len;
    if (len > 1) {
      smooth_sum += mean_squared_action_change(actions, len, static_cast<int>(dim));
      hf_sum += high_frequency_energy_share(actions, len, static_cast<int>(dim), env.spec().dt, hf_cutoff_hz);
    }
    if (has_success) {
      ++success_known;
      successes += success ? 1 : 0;
    }
  }
  const double n = episodes;
  double mean = 0;
  for (double r : res.returns) mean += r;
  mean /= n;
  double var = 0;
  for (double r : res.returns) var += (r - mean) * (r - mean);
  res.return_mean = mean;
  res.return_std = std::sqrt(var / n);  // population std over the test episodes
  res.length_mean = len_sum / n;
  res.smoothness = smooth_sum / n;
  res.hf_share = hf_sum / n;
  res.success_rate = success_known ? static_cast<double>(successes) / success_known : std::nan("");
  return res;
}

}  // namespace finerl
