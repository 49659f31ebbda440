#include "finerl/env/classic/tasks.hpp"

#include "finerl/env/classic/pendulum.hpp"

namespace finerl {

std::vector<EnvFactoryEntry> classic_tasks() {
  return {
      {"Pendulum",
       {"Pendulum-v1"},
       "Gymnasium Pendulum-v1: swing up and balance; obs [cos, sin, thdot], torque in [-2, 2], 200 steps x d",
       [](const EnvOptions& o) { return std::make_unique<Pendulum>(o.time_divisor); }},
  };
}

}  // namespace finerl
