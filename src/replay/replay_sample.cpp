// Replay sampling: uniform transitions and windows (starts uniform over all or over flagged steps), written
// into caller-owned reusable batches. Every output element is written on every call (zeros beyond a window's
// length), and vectors are only resized, so a repeated call with the same shapes allocates nothing.
#include <algorithm>
#include <cstring>
#include <string>

#include "finerl/core/error.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {
namespace {

size_t uz(int64_t v) {
  return static_cast<size_t>(v);
}

template <class T>
void copy_row(T* dst, const T* src, int n) {
  if (n > 0) std::memcpy(dst, src, uz(n) * sizeof(T));
}
template <class T>
void zero_row(T* dst, int64_t n) {
  if (n > 0) std::memset(dst, 0, uz(n) * sizeof(T));
}

}  // namespace

const float* ReplayBuffer::next_obs_ptr(int64_t logical) const {
  const size_t s = uz(slot(logical));
  if (st_.episode_end[s]) return &st_.final_obs[uz(st_.final_slot[s]) * uz(spec_.obs_dim)];
  return &st_.obs[uz(slot(logical + 1)) * uz(spec_.obs_dim)];
}

int64_t ReplayBuffer::draw_start(bool flagged_only, Rng& rng) const {
  const int64_t first = oldest(), end = sampleable_end();
  if (end <= first)
    throw UsageError("ReplayBuffer: cannot sample, no stored step has a known next observation");
  if (!flagged_only) return first + rng.below(end - first);
  // The FIFO lists the flagged steps oldest first; the newest step (its tail) is excluded while its next obs
  // is unknown. Drawing an FIFO position is exactly uniform over the flagged sampleable steps.
  int64_t count = st_.flag_count;
  if (count > 0 && end < st_.total && st_.flagged[uz(slot(st_.total - 1))]) --count;
  if (count <= 0)
    throw UsageError(
        "ReplayBuffer: flagged_starts requested but no stored flagged step has a known next observation");
  const int64_t k = rng.below(count);
  return logical_of_slot(st_.flag_fifo[uz((st_.flag_head + k) % spec_.capacity)]);
}

void ReplayBuffer::sample_transitions(int batch, Rng& rng, TransitionBatch& out) const {
  if (batch < 1)
    throw UsageError("ReplayBuffer::sample_transitions: batch = " + std::to_string(batch) + ", must be >= 1");
  const int od = spec_.obs_dim, ad = spec_.act_dim, bd = spec_.behaviour_dim;
  const size_t B = uz(batch);
  out.batch = batch;
  out.obs.resize(B * uz(od));
  out.action.resize(B * uz(ad));
  out.reward.resize(B);
  out.next_obs.resize(B * uz(od));
  out.terminal.resize(B);
  out.behaviour.resize(B * uz(bd));
  out.index.resize(B);
  for (size_t b = 0; b < B; ++b) {
    const int64_t i = draw_start(false, rng);
    const size_t s = uz(slot(i));
    copy_row(&out.obs[b * uz(od)], &st_.obs[s * uz(od)], od);
    copy_row(&out.action[b * uz(ad)], &st_.action[s * uz(ad)], ad);
    copy_row(out.behaviour.data() + b * uz(bd), st_.behaviour.data() + s * uz(bd), bd);
    copy_row(&out.next_obs[b * uz(od)], next_obs_ptr(i), od);
    out.reward[b] = st_.reward[s];
    out.terminal[b] = st_.terminated[s] ? 1.f : 0.f;
    out.index[b] = i;
  }
}

void ReplayBuffer::sample_windows(const WindowRequest& req, Rng& rng, WindowBatch& out) const {
  if (req.batch < 1)
    throw UsageError("ReplayBuffer::sample_windows: batch = " + std::to_string(req.batch) + ", must be >= 1");
  if (req.max_len < 1)
    throw UsageError("ReplayBuffer::sample_windows: max_len = " + std::to_string(req.max_len) +
                     ", must be >= 1");
  if (!req.lengths.empty() && req.lengths.size() != uz(req.batch))
    throw UsageError("ReplayBuffer::sample_windows: lengths has " + std::to_string(req.lengths.size()) +
                     " entries, expected batch = " + std::to_string(req.batch) + " (or none)");
  for (int32_t l : req.lengths)
    if (l < 1 || l > req.max_len)
      throw UsageError("ReplayBuffer::sample_windows: lengths entry " + std::to_string(l) +
                       " not in [1, max_len = " + std::to_string(req.max_len) + "]");
  const int od = spec_.obs_dim, ad = spec_.act_dim, bd = spec_.behaviour_dim;
  const size_t B = uz(req.batch), N = uz(req.max_len);
  out.batch = req.batch;
  out.max_len = req.max_len;
  out.obs.resize(B * (N + 1) * uz(od));
  out.action.resize(B * N * uz(ad));
  out.reward.resize(B * N);
  out.behaviour.resize(B * N * uz(bd));
  out.mask.resize(B * N);
  out.flagged.resize(B * N);
  out.length.resize(B);
  out.terminal.resize(B);
  out.episode_end.resize(B);
  out.has_prev.resize(B);
  out.prev_obs.resize(B * uz(od));
  out.prev_action.resize(B * uz(ad));
  out.prev_behaviour.resize(B * uz(bd));
  out.start.resize(B);

  const int64_t first = oldest(), end = sampleable_end();
  for (size_t b = 0; b < B; ++b) {
    const int64_t j = draw_start(req.flagged_starts, rng);
    const int64_t want = req.lengths.empty() ? req.max_len : req.lengths[b];
    // Cut at (c) the requested length, (b) the newest step without a known next obs, (a) the first episode
    // end.
    const int64_t limit = std::min(want, end - j);
    int64_t L = 0;
    float* o = &out.obs[b * (N + 1) * uz(od)];
    float* a = &out.action[b * N * uz(ad)];
    float* be = out.behaviour.data() + b * N * uz(bd);
    bool ended = false;
    const int64_t s0 = slot(j);
    while (L < limit && !ended) {
      const int64_t sl = s0 + L;  // ring slot of j + L without a division per step
      const size_t s = uz(sl < spec_.capacity ? sl : sl - spec_.capacity);
      const size_t k = uz(L);
      copy_row(o + k * uz(od), &st_.obs[s * uz(od)], od);
      copy_row(a + k * uz(ad), &st_.action[s * uz(ad)], ad);
      copy_row(be + k * uz(bd), st_.behaviour.data() + s * uz(bd), bd);
      out.reward[b * N + k] = st_.reward[s];
      out.mask[b * N + k] = 1.f;
      out.flagged[b * N + k] = st_.flagged[s] ? 1.f : 0.f;
      ended = st_.episode_end[s] != 0;
      ++L;
    }
    const size_t last = uz(slot(j + L - 1));
    copy_row(o + uz(L) * uz(od), next_obs_ptr(j + L - 1), od);
    zero_row(o + uz(L + 1) * uz(od), static_cast<int64_t>(N - uz(L)) * od);
    zero_row(a + uz(L) * uz(ad), static_cast<int64_t>(N - uz(L)) * ad);
    zero_row(be + uz(L) * uz(bd), static_cast<int64_t>(N - uz(L)) * bd);
    zero_row(&out.reward[b * N + uz(L)], static_cast<int64_t>(N - uz(L)));
    zero_row(&out.mask[b * N + uz(L)], static_cast<int64_t>(N - uz(L)));
    zero_row(&out.flagged[b * N + uz(L)], static_cast<int64_t>(N - uz(L)));
    out.length[b] = static_cast<int32_t>(L);
    out.terminal[b] = st_.terminated[last] ? 1.f : 0.f;
    out.episode_end[b] = st_.episode_end[last] ? 1.f : 0.f;
    out.start[b] = j;
    // The previous step belongs to this window's episode iff it is still stored and did not end an episode.
    const bool prev = j - 1 >= first && st_.episode_end[uz(slot(j - 1))] == 0;
    out.has_prev[b] = prev ? 1.f : 0.f;
    float* po = &out.prev_obs[b * uz(od)];
    float* pa = &out.prev_action[b * uz(ad)];
    float* pb = out.prev_behaviour.data() + b * uz(bd);
    if (prev) {
      const size_t ps = uz(slot(j - 1));
      copy_row(po, &st_.obs[ps * uz(od)], od);
      copy_row(pa, &st_.action[ps * uz(ad)], ad);
      copy_row(pb, st_.behaviour.data() + ps * uz(bd), bd);
    } else {
      zero_row(po, od);
      zero_row(pa, ad);
      zero_row(pb, bd);
    }
  }
}

}  // namespace finerl
