#pragma once
// The sustain process of SusACER (ICONIP 2023): at each env step the previous action is kept with probability
// 1 - p_t, where p_t = 1 / E_t and the expected action duration E_t follows the linear schedule of eq. 11,
//   E_t = E_0 + (1 - E_0) min(t / T_E, 1),
// never at an episode start, and never once an action has lasted L_max steps (then a new one is forced).
// Durations are therefore geometric with success probability p_t, cut at L_max.
#include <cstdint>
#include <string>

#include "finerl/core/archive.hpp"
#include "finerl/core/rng.hpp"

namespace finerl {

struct SustainSchedule {
  double e0 = 4.0;                            // E_0 >= 1: expected action duration at t = 0 (1 = no sustain)
  double t_e = 1e5;                           // T_E > 0: env steps over which E_t decreases linearly to 1
  double expected_duration(int64_t t) const;  // E_t (eq. 11)
  double decision_prob(int64_t t) const { return 1.0 / expected_duration(t); }  // p_t (eq. 1)
};

// What happened at one env step.
enum class SustainKind : int { Chosen = 0, Sustained = 1, Forced = 2 };

struct SustainDecision {
  SustainKind kind = SustainKind::Forced;
  double p = 1.0;  // p_t used for this step
  bool sustained() const { return kind == SustainKind::Sustained; }
};

class SustainProcess {
 public:
  SustainProcess(SustainSchedule schedule, int l_max);  // ConfigError on E_0 < 1, T_E <= 0, L_max < 1
  const SustainSchedule& schedule() const { return schedule_; }
  int l_max() const { return l_max_; }
  void reset();  // episode start: the next step must choose a new action
  // Decides step t (global env step counter): Forced at an episode start or when the current action has
  // lasted L_max steps, else Sustained with probability 1 - p_t, else Chosen. Draws one uniform only when not
  // forced.
  SustainDecision step(int64_t t, Rng& rng);
  int run_length() const { return state_.run_length; }
  void save(Archive& ar, const std::string& prefix) const;
  void load(const Archive& ar, const std::string& prefix);

 private:
  struct State {
    int run_length = 0;  // steps the current action has lasted (0 at an episode start)
    bool episode_start = true;
  };
  SustainSchedule schedule_;
  int l_max_;
  State state_;
};

}  // namespace finerl
