#include "finerl/env/vec_env.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "finerl/core/error.hpp"
#include "worker_pool.hpp"

namespace finerl {

VecEnv::VecEnv(std::vector<std::unique_ptr<Env>> envs, int threads, AutoresetMode mode)
    : envs_(std::move(envs)), mode_(mode) {
  if (envs_.empty()) throw UsageError("a vector env needs at least one env (num_envs >= 1)");
  if (threads < 1) throw UsageError("vector env threads = " + std::to_string(threads) + ": must be >= 1");
  const EnvSpec& s = envs_.front()->spec();
  for (size_t i = 1; i < envs_.size(); ++i) {
    const EnvSpec& o = envs_[i]->spec();
    if (o.id != s.id || o.observation.dim() != s.observation.dim() || o.action.dim() != s.action.dim() ||
        o.dt != s.dt)
      throw UsageError("vector env: env " + std::to_string(i) + " (" + o.id + ") is not a copy of env 0 (" +
                       s.id + ")");
  }
  threads_ = std::min(threads, num_envs());
  reset_seeds_.resize(envs_.size());
  needs_reset_.assign(envs_.size(), 0);
  errors_.resize(envs_.size());
  if (threads_ > 1) pool_ = std::make_unique<WorkerPool>(threads_ - 1);
}

VecEnv::~VecEnv() = default;

void VecEnv::reset(std::span<const uint64_t> seeds, std::span<float> obs_out) {
  const size_t n = envs_.size(), od = spec().observation.dim();
  if (seeds.size() != n)
    throw UsageError("vector env reset: " + std::to_string(seeds.size()) + " seeds for " + std::to_string(n) +
                     " envs");
  if (obs_out.size() != n * od)
    throw UsageError("vector env reset: observation buffer of " + std::to_string(obs_out.size()) +
                     " floats, expected " + std::to_string(n * od));
  for (size_t i = 0; i < n; ++i) {
    const auto obs = envs_[i]->reset(seeds[i]);
    std::memcpy(obs_out.data() + i * od, obs.data(), od * sizeof(float));
    reset_seeds_[i] = reset_seed_stream(seeds[i]);
    needs_reset_[i] = 0;
  }
  was_reset_ = true;
}

void VecEnv::check_sizes(std::span<const float> actions, const VecStepOutput& out) const {
  const size_t n = envs_.size(), od = spec().observation.dim(), ad = spec().action.dim();
  auto need = [](const char* what, size_t got, size_t want) {
    if (got != want)
      throw UsageError(std::string("vector env step: ") + what + " has " + std::to_string(got) +
                       " entries, expected " + std::to_string(want));
  };
  need("actions", actions.size(), n * ad);
  need("obs", out.obs.size(), n * od);
  need("rewards", out.rewards.size(), n);
  need("terminated", out.terminated.size(), n);
  need("truncated", out.truncated.size(), n);
  if (mode_ == AutoresetMode::SameStep) {
    need("final_obs", out.final_obs.size(), n * od);
    need("ended", out.ended.size(), n);
  }
  if (!was_reset_) throw UsageError("vector env step before reset");
}

void VecEnv::step_one(size_t i, std::span<const float> actions, const VecStepOutput& out) {
  const size_t od = spec().observation.dim(), ad = spec().action.dim();
  Env& e = *envs_[i];
  float* obs_row = out.obs.data() + i * od;
  if (mode_ == AutoresetMode::NextStep && needs_reset_[i]) {
    const auto obs = e.reset(reset_seeds_[i].derive_seed());
    std::memcpy(obs_row, obs.data(), od * sizeof(float));
    out.rewards[i] = 0.0;
    out.terminated[i] = out.truncated[i] = 0;
    needs_reset_[i] = 0;
    return;
  }
  const StepResult r = e.step(actions.subspan(i * ad, ad));
  out.rewards[i] = r.reward;
  out.terminated[i] = r.terminated ? 1 : 0;
  out.truncated[i] = r.truncated ? 1 : 0;
  const bool ended = r.terminated || r.truncated;
  if (mode_ == AutoresetMode::NextStep) {
    std::memcpy(obs_row, r.obs.data(), od * sizeof(float));
    needs_reset_[i] = ended ? 1 : 0;
    return;
  }
  out.ended[i] = ended ? 1 : 0;
  if (!ended) {
    std::memcpy(obs_row, r.obs.data(), od * sizeof(float));
    return;
  }
  std::memcpy(out.final_obs.data() + i * od, r.obs.data(), od * sizeof(float));
  const auto obs = e.reset(reset_seeds_[i].derive_seed());
  std::memcpy(obs_row, obs.data(), od * sizeof(float));
}

void VecEnv::step(std::span<const float> actions, const VecStepOutput& out) {
  check_sizes(actions, out);
  const size_t n = envs_.size();
  auto part = [&](int p) {
    const size_t parts = static_cast<size_t>(threads_);
    const size_t lo = n * static_cast<size_t>(p) / parts, hi = n * static_cast<size_t>(p + 1) / parts;
    for (size_t i = lo; i < hi; ++i) {
      try {
        step_one(i, actions, out);
      } catch (...) {
        errors_[i] = std::current_exception();
      }
    }
  };
  if (pool_)
    pool_->run(part);
  else
    part(0);
  for (auto& err : errors_)
    if (err) {
      const std::exception_ptr first = err;
      std::fill(errors_.begin(), errors_.end(), nullptr);
      std::rethrow_exception(first);
    }
}

}  // namespace finerl
