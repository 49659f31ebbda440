#pragma once
// Seeded random streams. One run seed derives one independent stream per component (by name), so that e.g.
// evaluation never disturbs training. The generator is xoshiro256** (tiny state, fast, exactly reproducible
// across platforms); the normal sampler is Box-Muller with its spare value kept in the state, so a stream's
// whole state is 5 words and checkpoints restore it exactly.
#include <array>
#include <cstdint>
#include <string_view>

namespace finerl {

struct RngState {
  std::array<uint64_t, 4> s{};
  double spare_normal = 0.0;
  bool has_spare = false;
};

class Rng {
 public:
  Rng() : Rng(0) {}
  explicit Rng(uint64_t seed);
  // Stream `name` of run seed `seed`: independent of other names, stable across versions.
  static Rng derive(uint64_t seed, std::string_view name);

  uint64_t next_u64();
  uint64_t derive_seed() { return next_u64(); }  // a seed for a sub-component (e.g. an env reset)
  double uniform();                              // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int64_t below(int64_t n);  // uniform integer in [0, n), n > 0
  double normal();           // N(0, 1)
  double normal(double mean, double std) { return mean + std * normal(); }
  int64_t geometric(double p);  // number of trials to first success, support {1, 2, ...}
  bool bernoulli(double p) { return uniform() < p; }

  const RngState& state() const { return state_; }
  void set_state(const RngState& st) { state_ = st; }

 private:
  RngState state_;
};

// 64-bit FNV-1a of a string; used to name streams.
uint64_t hash_name(std::string_view name);

}  // namespace finerl
