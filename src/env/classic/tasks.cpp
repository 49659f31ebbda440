#include "finerl/env/classic/tasks.hpp"

#include "finerl/env/classic/pendulum.hpp"

namespace finerl {

std::vector<EnvFactoryEntry> classic_tasks() {
  return {
      {"Pendulum",
       {"Pendulum-v1"},
       "swing up and balance a pendulum; obs 3, act 1, dt 0.05 s, 200 steps (Gymnasium Pendulum-v1)",
       [](const EnvOptions& o) { return std::make_unique<Pendulum>(o.time_divisor); }},
  };
}

}  // namespace finerl
