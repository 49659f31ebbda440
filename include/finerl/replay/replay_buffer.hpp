#pragma once
// Replay buffer: a preallocated struct-of-arrays ring of env steps (docs/replay.md). Each step is
// stored once (s_t, a_t, r_t, flags, behaviour data); the next observation s_{t+1} is the following step's
// obs, except at episode ends, where the true final obs is kept in a separate ring of final-obs slots.
// Sampling writes into caller-owned reusable batch structs, so repeated sampling with the same shapes
// allocates nothing.
//
// Window rules: start j uniform over stored steps whose next obs is known (or over flagged such steps); the
// window is cut at (a) the first episode end (inclusive), (b) the newest step whose next observation is not
// yet known (the most recently pushed step, unless it ended an episode), (c) the requested length.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/replay/zeroed_vector.hpp"

namespace finerl {

struct ReplaySpec {
  int64_t capacity;
  int obs_dim;
  int act_dim;
  int behaviour_dim = 0;
  int64_t final_obs_capacity =
      0;  // 0 = auto: max(1024, capacity / 16); grows (off the sampling path) if full
};

struct StepRecord {                    // one env step, pushed once
  std::span<const float> obs, action;  // s_t, a_t
  float reward = 0;
  bool terminated = false;
  bool episode_end = false;               // episode_end = terminated || truncated
  std::span<const float> final_obs = {};  // true s_{t+1}, required iff episode_end (else the next step's obs)
  std::span<const float> behaviour =
      {};               // behaviour_dim floats (ACER: ln pi_old; ACERAC: actor mean A(s_t) ...)
  bool flagged = true;  // e.g. SusACER decision step
};

struct TransitionBatch {  // reusable output of sample_transitions
  int batch = 0;
  std::vector<float> obs, action, reward, next_obs, terminal,
      behaviour;               // [B,obs] [B,act] [B] [B,obs] [B] [B,beh]
  std::vector<int64_t> index;  // [B] logical step index
};

struct WindowRequest {
  int batch = 256;
  int max_len = 1;
  std::span<const int32_t> lengths =
      {};                       // optional per-sample requested length (1..max_len); empty = max_len
  bool flagged_starts = false;  // starts drawn uniformly among flagged steps only
};

struct WindowBatch {  // reusable output of sample_windows; zero-filled beyond each length
  int batch = 0, max_len = 0;
  std::vector<float> obs;     // [B, max_len+1, obs_dim]: obs[b][k] = s_{j+k} for k < L; obs[b][L] = s_{j+L}
                              // (the following step's obs, or the stored final obs at an episode end)
  std::vector<float> action;  // [B, max_len, act_dim]
  std::vector<float> reward;  // [B, max_len]
  std::vector<float> behaviour;    // [B, max_len, behaviour_dim]
  std::vector<float> mask;         // [B, max_len]  1 for k < L
  std::vector<float> flagged;      // [B, max_len]
  std::vector<int32_t> length;     // [B]  L >= 1
  std::vector<float> terminal;     // [B]  1 if step j+L-1 is a true terminal (no bootstrap from obs[b][L])
  std::vector<float> episode_end;  // [B]  1 if step j+L-1 ends its episode (terminal or truncated)
  std::vector<float> has_prev;     // [B]  1 if step j-1 is in the buffer and belongs to the same episode
  std::vector<float> prev_obs, prev_action,
      prev_behaviour;          // [B, obs] [B, act] [B, beh], zero when has_prev = 0
  std::vector<int64_t> start;  // [B] logical index j
};

class ReplayBuffer {
 public:
  explicit ReplayBuffer(const ReplaySpec&);  // preallocates everything (struct of arrays)
  void push(const StepRecord&);
  int64_t size() const;
  int64_t capacity() const;
  const ReplaySpec& spec() const;
  bool can_sample() const;  // at least one step with a known next obs
  // Uniform over the stored steps whose next obs is known.
  void sample_transitions(int batch, Rng& rng, TransitionBatch& out) const;
  void sample_windows(const WindowRequest& req, Rng& rng, WindowBatch& out) const;
  size_t bytes_per_step() const;
  size_t memory_bytes() const;
  void save(Archive& ar, const std::string& prefix) const;
  void load(const Archive& ar, const std::string& prefix);

 private:
  // Mutable state, serialised whole by save/load. Logical step index i (0, 1, 2, ... since construction)
  // lives in ring slot i % capacity; the steps [total - size, total) are stored.
  struct State {
    int64_t total = 0;  // number of steps ever pushed (= the next logical index)
    int64_t size = 0;
    // The per-step arrays are calloc'ed (zeroed_vector.hpp): untouched pages cost no memory until written.
    ZeroedVector<float> obs, action, reward, behaviour;      // [cap, obs] [cap, act] [cap] [cap, beh]
    ZeroedVector<uint8_t> terminated, episode_end, flagged;  // [cap] each
    std::vector<int32_t> final_slot;   // [cap] final-obs slot of an episode-end step, -1 otherwise
    std::vector<float> final_obs;      // [final_cap, obs] true s_{t+1} of episode-end steps
    std::vector<int64_t> final_owner;  // [final_cap] logical index of the owning step, -1 = never used
    int64_t final_cursor = 0;          // slots are handed out in FIFO order; this one is the oldest
    ZeroedVector<int32_t> flag_fifo;   // [cap] ring slots of the stored flagged steps, oldest first
    int64_t flag_head = 0, flag_count = 0;
  };

  int64_t slot(int64_t logical) const { return logical % spec_.capacity; }
  int64_t oldest() const { return st_.total - st_.size; }
  int64_t sampleable_end() const;  // one past the newest logical index whose next obs is known
  int64_t logical_of_slot(int64_t s) const;
  int64_t draw_start(bool flagged_only, Rng& rng) const;
  const float* next_obs_ptr(int64_t logical) const;
  int32_t take_final_slot(int64_t owner);
  void grow_final_ring();
  void rebuild_flag_fifo();

  ReplaySpec spec_;
  State st_;
};

}  // namespace finerl
