#include "finerl/explore/sustain.hpp"

#include <algorithm>
#include <cmath>

#include "finerl/core/error.hpp"

namespace finerl {

double SustainSchedule::expected_duration(int64_t t) const {
  // SusACER eq. 11: E_t = E_0 + (1 - E_0) min(t / T_E, 1).
  const double frac = std::min(static_cast<double>(t) / t_e, 1.0);
  return e0 + (1.0 - e0) * frac;
}

SustainProcess::SustainProcess(SustainSchedule schedule, int l_max) : schedule_(schedule), l_max_(l_max) {
  if (!(schedule_.e0 >= 1.0) || !std::isfinite(schedule_.e0))
    throw ConfigError("sustain E_0 = " + std::to_string(schedule_.e0) + " is out of range: must be >= 1");
  if (!(schedule_.t_e > 0.0))
    throw ConfigError("sustain T_E = " + std::to_string(schedule_.t_e) + " is out of range: must be > 0");
  if (l_max_ < 1)
    throw ConfigError("sustain L_max = " + std::to_string(l_max_) + " is out of range: must be >= 1");
}

void SustainProcess::reset() {
  state_.run_length = 0;
  state_.episode_start = true;
}

SustainDecision SustainProcess::step(int64_t t, Rng& rng) {
  SustainDecision d;
  d.p = schedule_.decision_prob(t);
  const bool can_sustain = !state_.episode_start && state_.run_length < l_max_;
  if (!can_sustain) {
    d.kind = SustainKind::Forced;
  } else {
    d.kind = rng.uniform() < 1.0 - d.p ? SustainKind::Sustained : SustainKind::Chosen;
  }
  state_.run_length = d.sustained() ? state_.run_length + 1 : 1;
  state_.episode_start = false;
  return d;
}

void SustainProcess::save(Archive& ar, const std::string& prefix) const {
  ar.put<int32_t>(prefix + "/run_length", state_.run_length);
  ar.put<uint8_t>(prefix + "/episode_start", state_.episode_start ? 1 : 0);
}

void SustainProcess::load(const Archive& ar, const std::string& prefix) {
  state_.run_length = ar.get<int32_t>(prefix + "/run_length");
  state_.episode_start = ar.get<uint8_t>(prefix + "/episode_start") != 0;
}

}  // namespace finerl
