#pragma once
// Experiment plans: a YAML file that expands into cells (algo x env x time divisor x seed x variant), each
// one `finerl train` run with a stable folder name. Format (docs/reproduce.md has the full reference):
//
//   name: tnnls                            # default output folder runs/<name>
//   description: "..."
//   algos: [acer, acerac, sac]
//   envs: [Hopper, Walker2d]
//   time_divisors: [1, 3, 10]              # default [1]
//   seeds: [0, 1, 2, 3, 4]                 # or a count: `seeds: 5` = 0..4
//   budget:                                # base (d = 1) values; a cell at divisor d gets value * d
//                                          # (train.steps / eval_every / learning_starts are env steps of the
//                                          run)
//     steps: 3e6                          # or a map algo -> value: {hac: 5e5, hits: 8e5}
//     eval_every: 30000
//     eval_episodes: 5                     # not multiplied by d
//     learning_starts: 1e4                 # optional, or {acer: 1e3, sac: 1e4}; train.learning_starts =
//     value * d
//                                          # (unset: the agent's/preset's own value, which --scale cannot
//                                          shrink)
//   preset: "{algo}/tnnls"                 # optional --preset ({algo} replaced, and {env} by the env name in
//                                          # lower case: "{algo}/{env}"), or a map {acer: acer/tnnls}
//   set: {train.foo: 1}                    # --set for every cell (base values; the trainer/agents scale
//   them) overrides:                             # conditional --set; `when` fields: algo, env, d, variant
//   (value|list)
//     - when: {algo: susacer, env: Ant}
//       set: {susacer.e0: 4, susacer.t_e: 3e4}
//   variants:                              # named override sets, crossed with everything else
//     - {name: short, set: {acerac.n: 1}}
//   sweep: {susacer.e0: [2, 4, 8], susacer.t_e: [3e4, 1e5, 3e5]}   # generates variants (cartesian product)
//   variant_algos: [susacer]               # optional: variants apply only to these algos (others run once)
//   scale_keys: [susacer.t_e]               # --set keys that --scale multiplies too (budgets always scale)
//
// An overrides clause must apply: a `when` value no cell has on its axis, or a clause no cell satisfies, is an
// error naming the clause (overrides[i]).
// Cells are ordered seed-major (all tasks of seed 0 first), so a partly run grid already covers every task.
// `scale` (finerl grid --scale) multiplies steps, eval_every, learning_starts and every `scale_keys` value
// (integers rounded, at least 1).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace finerl {

struct PlanCell {
  int index = 0;
  std::string name;  // "<env>-d<d>-<algo>[-<variant>]-s<seed>", also the run folder name
  std::string algo, env;
  int time_divisor = 1;
  int64_t seed = 0;
  std::string variant;  // "" when the plan has no variants (or they do not apply to this algo)
  std::string preset;
  int64_t steps = 0;          // env steps of this run: budget.steps * d * scale
  int64_t eval_every = 0;     // env steps between evaluations: budget.eval_every * d * scale
  int64_t eval_episodes = 0;  // 0 = trainer default
  std::vector<std::pair<std::string, std::string>> sets;  // --set key=value, in application order
};

struct Plan {
  std::string name, description, source;
  double scale = 1.0;
  std::vector<PlanCell> cells;
};

// Throws ConfigError naming the plan file, the field and the problem (every bad overrides clause at once). Only
// the plan itself is checked here: the CLI checks each cell's config by `finerl train`'s rules
// (apps/finerl/run_setup.hpp, check_run).
Plan parse_plan(const std::string& yaml_text, const std::string& source, double scale = 1.0);
Plan load_plan(const std::string& path, double scale = 1.0);

// Arguments of `finerl train` for one cell (without the program name and without "train").
std::vector<std::string> train_args(const PlanCell& cell, const std::string& run_dir, int threads);

// Quotes an argument for display as a shell command ('...' when it has characters the shell would interpret).
std::string shell_quote(const std::string& arg);

}  // namespace finerl
