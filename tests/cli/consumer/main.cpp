// Uses finerl as a library: make_env, make_agent, Trainer, exactly as README.md shows.
#include <finerl/algo/registry.hpp>
#include <finerl/env/env.hpp>
#include <finerl/nn/allocator.hpp>
#include <finerl/nn/threads.hpp>
#include <finerl/train/trainer.hpp>

#include <cstdio>

int main() {
  finerl::nn::configure_threads(1);
  if (!finerl::nn::configure_allocator().applied) return 2;
  auto env = finerl::make_env("Pendulum", {.time_divisor = 2});
  auto eval_env = finerl::make_env("Pendulum", {.time_divisor = 2});
  finerl::Config cfg;
  auto agent = finerl::make_agent("random", {env->spec(), cfg, /*seed=*/1});
  finerl::TrainerOptions opts = finerl::TrainerOptions::from(cfg, env->spec(), agent->schedule());
  opts.total_steps = 800;
  opts.eval_every = 400;
  opts.eval_episodes = 1;
  opts.progress = finerl::ProgressMode::None;
  finerl::Trainer trainer(*env, *eval_env, *agent, opts);
  trainer.run();
  const auto& rows = trainer.state().metrics.rows();
  std::printf("consumer: %zu rows, last return %.1f, dt %.3f\n", rows.size(), rows.back().eval_return_mean,
              env->spec().dt);
  return rows.size() == 3 && env->spec().dt == 0.025 ? 0 : 1;
}
