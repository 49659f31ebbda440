// Replay buffer storage: construction, push (ring overwrite, final-obs slots, flagged-step FIFO), memory
// accounting and checkpointing. Sampling lives in replay_sample.cpp.
#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

#include "finerl/core/error.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {
namespace {

std::string key(const std::string& prefix, const char* name) {
  return prefix.empty() ? std::string(name) : prefix + "/" + name;
}

void check_dim(const char* field, int64_t value, int64_t lo, int64_t hi) {
  if (value < lo || value > hi)
    throw ConfigError("replay." + std::string(field) + " = " + std::to_string(value) + ": must be in [" +
                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void check_span(const char* field, size_t got, int want) {
  if (got != static_cast<size_t>(want))
    throw UsageError("ReplayBuffer::push: " + std::string(field) + " has " + std::to_string(got) +
                     " floats, expected " + std::to_string(want));
}

size_t udim(int d) {
  return static_cast<size_t>(d);
}
size_t urow(int64_t row, int d) {
  return static_cast<size_t>(row) * udim(d);
}

}  // namespace

ReplayBuffer::ReplayBuffer(const ReplaySpec& spec) : spec_(spec) {
  constexpr int64_t kMaxSlots = std::numeric_limits<int32_t>::max();  // slots are stored as int32
  check_dim("capacity", spec.capacity, 1, kMaxSlots);
  check_dim("obs_dim", spec.obs_dim, 1, 1 << 20);
  check_dim("act_dim", spec.act_dim, 1, 1 << 20);
  check_dim("behaviour_dim", spec.behaviour_dim, 0, 1 << 20);
  check_dim("final_obs_capacity", spec.final_obs_capacity, 0, kMaxSlots);
  const int64_t cap = spec.capacity;
  const int64_t fcap =
      spec.final_obs_capacity > 0 ? spec.final_obs_capacity : std::max<int64_t>(1024, spec.capacity / 16);
  // resize, not assign: the zeros come from calloc, and pages stay unmapped until a step is written.
  st_.obs.resize(urow(cap, spec.obs_dim));
  st_.action.resize(urow(cap, spec.act_dim));
  st_.reward.resize(static_cast<size_t>(cap));
  st_.behaviour.resize(urow(cap, spec.behaviour_dim));
  st_.terminated.resize(static_cast<size_t>(cap));
  st_.episode_end.resize(static_cast<size_t>(cap));
  st_.flagged.resize(static_cast<size_t>(cap));
  st_.final_slot.assign(static_cast<size_t>(cap), -1);
  st_.final_obs.assign(urow(fcap, spec.obs_dim), 0.f);
  st_.final_owner.assign(static_cast<size_t>(fcap), -1);
  st_.flag_fifo.resize(static_cast<size_t>(cap));
}

int64_t ReplayBuffer::size() const {
  return st_.size;
}
int64_t ReplayBuffer::capacity() const {
  return spec_.capacity;
}
const ReplaySpec& ReplayBuffer::spec() const {
  return spec_;
}

int64_t ReplayBuffer::sampleable_end() const {
  if (st_.size == 0) return st_.total;
  // Every stored step but the newest has its successor stored; the newest knows its next obs only at an
  // episode end.
  const bool newest_ended = st_.episode_end[static_cast<size_t>(slot(st_.total - 1))] != 0;
  return newest_ended ? st_.total : st_.total - 1;
}

bool ReplayBuffer::can_sample() const {
  return sampleable_end() > oldest();
}

int64_t ReplayBuffer::logical_of_slot(int64_t s) const {
  const int64_t first = oldest();
  return first + (s - slot(first) + spec_.capacity) % spec_.capacity;
}

// Final-obs slots are handed out in push order, so the slot at the cursor always holds the oldest entry. It
// is free when its owner has been overwritten in the step ring; otherwise every slot is live and the ring
// grows.
int32_t ReplayBuffer::take_final_slot(int64_t owner) {
  const size_t c = static_cast<size_t>(st_.final_cursor);
  const int64_t prev_owner = st_.final_owner[c];
  if (prev_owner >= 0 && prev_owner >= oldest()) {
    grow_final_ring();
    return take_final_slot(owner);
  }
  st_.final_owner[c] = owner;
  st_.final_cursor = (st_.final_cursor + 1) % static_cast<int64_t>(st_.final_owner.size());
  return static_cast<int32_t>(c);
}

// Rare (only when more episode ends are live than final-obs slots exist) and never on the sampling path:
// doubles the ring, moving the entries in FIFO order to the front and re-pointing their steps.
void ReplayBuffer::grow_final_ring() {
  const int64_t old_cap = static_cast<int64_t>(st_.final_owner.size());
  const int64_t new_cap = std::min<int64_t>(2 * old_cap, std::numeric_limits<int32_t>::max());
  if (new_cap == old_cap)
    throw Error("ReplayBuffer: final-obs ring cannot grow beyond " + std::to_string(old_cap));
  std::vector<float> obs(urow(new_cap, spec_.obs_dim), 0.f);
  std::vector<int64_t> owner(static_cast<size_t>(new_cap), -1);
  int64_t n = 0;
  for (int64_t k = 0; k < old_cap; ++k) {
    const size_t from = static_cast<size_t>((st_.final_cursor + k) % old_cap);
    const int64_t o = st_.final_owner[from];
    if (o < 0 || o < oldest()) continue;  // unused or dead: drop
    std::memcpy(&obs[urow(n, spec_.obs_dim)], &st_.final_obs[urow(static_cast<int64_t>(from), spec_.obs_dim)],
                udim(spec_.obs_dim) * sizeof(float));
    owner[static_cast<size_t>(n)] = o;
    st_.final_slot[static_cast<size_t>(slot(o))] = static_cast<int32_t>(n);
    ++n;
  }
  st_.final_obs = std::move(obs);
  st_.final_owner = std::move(owner);
  st_.final_cursor = n;
}

void ReplayBuffer::push(const StepRecord& r) {
  check_span("obs", r.obs.size(), spec_.obs_dim);
  check_span("action", r.action.size(), spec_.act_dim);
  check_span("behaviour", r.behaviour.size(), spec_.behaviour_dim);
  if (r.terminated && !r.episode_end)
    throw UsageError("ReplayBuffer::push: terminated = true requires episode_end = true");
  if (r.episode_end)
    check_span("final_obs (required at an episode end)", r.final_obs.size(), spec_.obs_dim);
  else if (!r.final_obs.empty())
    throw UsageError("ReplayBuffer::push: final_obs given for a step with episode_end = false");

  const int64_t t = st_.total;
  const int64_t s = slot(t);
  const size_t us = static_cast<size_t>(s);
  if (st_.size == spec_.capacity) {  // overwrite the oldest step (logical t - capacity)
    if (st_.flagged[us]) {           // it is the head of the flagged FIFO
      st_.flag_head = (st_.flag_head + 1) % spec_.capacity;
      --st_.flag_count;
    }
  } else {
    ++st_.size;
  }
  st_.total = t + 1;  // from here on, oldest() excludes the overwritten step, so its final-obs slot is free

  std::memcpy(&st_.obs[urow(s, spec_.obs_dim)], r.obs.data(), r.obs.size_bytes());
  std::memcpy(&st_.action[urow(s, spec_.act_dim)], r.action.data(), r.action.size_bytes());
  if (spec_.behaviour_dim > 0)
    std::memcpy(&st_.behaviour[urow(s, spec_.behaviour_dim)], r.behaviour.data(), r.behaviour.size_bytes());
  st_.reward[us] = r.reward;
  st_.terminated[us] = r.terminated;
  st_.episode_end[us] = r.episode_end;
  st_.flagged[us] = r.flagged;
  st_.final_slot[us] = -1;
  if (r.episode_end) {
    const int32_t f = take_final_slot(t);
    st_.final_slot[us] = f;
    std::memcpy(&st_.final_obs[urow(f, spec_.obs_dim)], r.final_obs.data(), r.final_obs.size_bytes());
  }
  if (r.flagged) {
    st_.flag_fifo[static_cast<size_t>((st_.flag_head + st_.flag_count) % spec_.capacity)] =
        static_cast<int32_t>(s);
    ++st_.flag_count;
  }
}

size_t ReplayBuffer::bytes_per_step() const {
  // obs + action + reward + behaviour floats, three flag bytes, the final-slot index and the flagged-FIFO
  // entry.
  return sizeof(float) * (udim(spec_.obs_dim) + udim(spec_.act_dim) + 1 + udim(spec_.behaviour_dim)) + 3 +
         2 * sizeof(int32_t);
}

size_t ReplayBuffer::memory_bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return b(st_.obs) + b(st_.action) + b(st_.reward) + b(st_.behaviour) + b(st_.terminated) +
         b(st_.episode_end) + b(st_.flagged) + b(st_.final_slot) + b(st_.final_obs) + b(st_.final_owner) +
         b(st_.flag_fifo);
}

// Only the filled slots are written: before the first wraparound they are slots [0, size), after it all of
// them.
void ReplayBuffer::save(Archive& ar, const std::string& prefix) const {
  ar.put(key(prefix, "capacity"), spec_.capacity);
  ar.put(key(prefix, "obs_dim"), spec_.obs_dim);
  ar.put(key(prefix, "act_dim"), spec_.act_dim);
  ar.put(key(prefix, "behaviour_dim"), spec_.behaviour_dim);
  ar.put(key(prefix, "total"), st_.total);
  ar.put(key(prefix, "size"), st_.size);
  const size_t n = static_cast<size_t>(st_.size);
  auto rows = [&](const char* name, const auto& v, size_t width) {
    using T = std::decay_t<decltype(v[0])>;
    ar.put_span<T>(key(prefix, name), std::span<const T>(v.data(), n * width));
  };
  rows("obs", st_.obs, udim(spec_.obs_dim));
  rows("action", st_.action, udim(spec_.act_dim));
  rows("reward", st_.reward, 1);
  rows("behaviour", st_.behaviour, udim(spec_.behaviour_dim));
  rows("terminated", st_.terminated, 1);
  rows("episode_end", st_.episode_end, 1);
  rows("flagged", st_.flagged, 1);
  rows("final_slot", st_.final_slot, 1);
  ar.put_vector(key(prefix, "final_obs"), st_.final_obs);
  ar.put_vector(key(prefix, "final_owner"), st_.final_owner);
  ar.put(key(prefix, "final_cursor"), st_.final_cursor);
}

// Every entry is checked before anything is copied, so a refused checkpoint leaves the buffer as it was (and
// usable): the per-step arrays are this buffer's preallocated ones and are only written once all checks pass.
void ReplayBuffer::load(const Archive& ar, const std::string& prefix) {
  auto expect = [&](const char* name, int64_t mine, int64_t theirs) {
    if (mine != theirs)
      throw CheckpointError("replay checkpoint '" + key(prefix, name) + "' = " + std::to_string(theirs) +
                            " does not match this buffer's " + name + " = " + std::to_string(mine));
  };
  expect("capacity", spec_.capacity, ar.get<int64_t>(key(prefix, "capacity")));
  expect("obs_dim", spec_.obs_dim, ar.get<int>(key(prefix, "obs_dim")));
  expect("act_dim", spec_.act_dim, ar.get<int>(key(prefix, "act_dim")));
  expect("behaviour_dim", spec_.behaviour_dim, ar.get<int>(key(prefix, "behaviour_dim")));
  const int64_t cap = spec_.capacity;
  const int64_t total = ar.get<int64_t>(key(prefix, "total"));
  const int64_t size = ar.get<int64_t>(key(prefix, "size"));
  // total < 2^62: far beyond any run, and push() can count on from there without overflow.
  if (size < 0 || size > cap || total < size || (size < cap && total != size) || total >= (int64_t{1} << 62))
    throw CheckpointError("replay checkpoint '" + prefix +
                          "': inconsistent total = " + std::to_string(total) +
                          ", size = " + std::to_string(size) + " (capacity " + std::to_string(cap) + ")");
  const size_t n = static_cast<size_t>(size);
  // The stored rows: n x width elements of T each.
  auto rows = [&](const char* name, size_t width, size_t elem) -> const std::string& {
    const std::string& b = ar.get_bytes(key(prefix, name));
    if (b.size() != n * width * elem)
      throw CheckpointError("archive entry '" + key(prefix, name) + "' has " + std::to_string(b.size()) +
                            " bytes, expected " + std::to_string(n * width * elem) +
                            " (mismatched checkpoint)");
    return b;
  };
  const std::string& obs = rows("obs", udim(spec_.obs_dim), sizeof(float));
  const std::string& action = rows("action", udim(spec_.act_dim), sizeof(float));
  const std::string& reward = rows("reward", 1, sizeof(float));
  const std::string& behaviour = rows("behaviour", udim(spec_.behaviour_dim), sizeof(float));
  const std::string& terminated = rows("terminated", 1, 1);
  const std::string& episode_end = rows("episode_end", 1, 1);
  const std::string& flagged = rows("flagged", 1, 1);
  const std::string& final_slot = rows("final_slot", 1, sizeof(int32_t));
  std::vector<float> final_obs = ar.get_vector<float>(key(prefix, "final_obs"));
  std::vector<int64_t> final_owner = ar.get_vector<int64_t>(key(prefix, "final_owner"));
  const int64_t final_cursor = ar.get<int64_t>(key(prefix, "final_cursor"));
  const int64_t fcap = static_cast<int64_t>(final_owner.size());
  if (fcap == 0 || fcap > std::numeric_limits<int32_t>::max() ||
      final_obs.size() != urow(fcap, spec_.obs_dim) || final_cursor < 0 || final_cursor >= fcap)
    throw CheckpointError("replay checkpoint '" + prefix + "': final-obs ring of " + std::to_string(fcap) +
                          " slots does not match its data (" + std::to_string(final_obs.size()) +
                          " floats, cursor " + std::to_string(final_cursor) + ")");
  for (int64_t f = 0; f < fcap; ++f)
    if (final_owner[static_cast<size_t>(f)] < -1 || final_owner[static_cast<size_t>(f)] >= total)
      throw CheckpointError("replay checkpoint '" + prefix + "': final-obs slot " + std::to_string(f) +
                            " names step " + std::to_string(final_owner[static_cast<size_t>(f)]) +
                            ", not a step pushed so far (" + std::to_string(total) + ")");
  // An episode-end step owns its final-obs slot; any other step has none.
  const int64_t first = total - size;
  for (size_t i = 0; i < n; ++i) {
    int32_t f;
    std::memcpy(&f, final_slot.data() + i * sizeof(int32_t), sizeof f);
    const int64_t logical = first + (static_cast<int64_t>(i) - first % cap + cap) % cap;
    const bool ok =
        episode_end[i] != 0 ? f >= 0 && f < fcap && final_owner[static_cast<size_t>(f)] == logical : f == -1;
    if (!ok)
      throw CheckpointError("replay checkpoint '" + prefix + "': step slot " + std::to_string(i) +
                            " has an invalid final-obs slot " + std::to_string(f));
  }
  // All checks passed: copy the stored rows into this buffer's arrays and zero the rest.
  auto copy = [&](auto& v, const std::string& bytes, size_t width, auto fill) {
    using T = std::decay_t<decltype(v[0])>;
    if (!bytes.empty()) std::memcpy(v.data(), bytes.data(), bytes.size());
    std::fill(v.begin() + static_cast<std::ptrdiff_t>(n * width), v.end(), static_cast<T>(fill));
  };
  copy(st_.obs, obs, udim(spec_.obs_dim), 0);
  copy(st_.action, action, udim(spec_.act_dim), 0);
  copy(st_.reward, reward, 1, 0);
  copy(st_.behaviour, behaviour, udim(spec_.behaviour_dim), 0);
  copy(st_.terminated, terminated, 1, 0);
  copy(st_.episode_end, episode_end, 1, 0);
  copy(st_.flagged, flagged, 1, 0);
  copy(st_.final_slot, final_slot, 1, -1);
  st_.total = total;
  st_.size = size;
  st_.final_obs = std::move(final_obs);
  st_.final_owner = std::move(final_owner);
  st_.final_cursor = final_cursor;
  rebuild_flag_fifo();
}

// The flagged FIFO is derived data (the flagged steps in logical order), so it is rebuilt rather than stored.
void ReplayBuffer::rebuild_flag_fifo() {
  st_.flag_head = 0;
  st_.flag_count = 0;
  for (int64_t i = oldest(); i < st_.total; ++i)
    if (st_.flagged[static_cast<size_t>(slot(i))])
      st_.flag_fifo[static_cast<size_t>(st_.flag_count++)] = static_cast<int32_t>(slot(i));
}

}  // namespace finerl
