// libFuzzer target `checkpoint`: checkpoint files (finerl train --resume, finerl eval; docs/usage.md, "The
// run folder") through the archive reader and the torch-free component loads. Two ways in:
//  - an input that starts with the archive magic is a whole file: Archive::deserialize and Archive::read_file
//    (which must agree), then Trainer::load_checkpoint of a random-agent Pendulum run, and the loads below;
//  - any other input is split into (key, value) blobs (FuzzedDataProvider strings), written as a valid
//    archive and read back (must round-trip), then loaded: so the checksum does not stop the fuzzer at the
//    door.
// Loads: ReplayBuffer::load, SubgoalThreshold::load, MetricsTable::load, the random streams
// (Archive::get_rng), each followed by use of what was loaded; after a refused load the component must still
// work.
#include <fuzzer/FuzzedDataProvider.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "checkpoint_setup.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/train/metrics.hpp"
#include "fuzz_common.hpp"

namespace {

using finerl::Archive;
using finerl::fuzz::check;
using finerl::fuzz::documented;

// The file Archive::read_file and Trainer::load_checkpoint read, removed at exit.
struct TempFile {
  std::string path =
      (std::filesystem::temp_directory_path() / ("finerl-fuzz-" + std::to_string(::getpid()) + ".ckpt"))
          .string();
  ~TempFile() { std::remove(path.c_str()); }
};
const std::string& temp_path() {
  static const TempFile file;
  return file.path;
}
void write_temp(std::string_view bytes) {
  std::ofstream out(temp_path(), std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Pushes a few steps (an episode end among them) and samples: whatever state the buffer holds must serve.
void use_replay(finerl::ReplayBuffer& rb, finerl::Rng& rng) {
  const auto& s = rb.spec();
  std::vector<float> obs(static_cast<size_t>(s.obs_dim), 0.5f), act(static_cast<size_t>(s.act_dim), -0.5f);
  std::vector<float> beh(static_cast<size_t>(s.behaviour_dim), 0.25f), fin(obs.size(), 1.0f);
  auto sample = [&] {
    if (!rb.can_sample()) return;
    finerl::TransitionBatch tb;
    rb.sample_transitions(3, rng, tb);
    finerl::WindowBatch wb;
    const std::array<int32_t, 3> lengths{1, 3, 2};
    rb.sample_windows({.batch = 3, .max_len = 3, .lengths = lengths}, rng, wb);
    documented("sample_windows (flagged starts)",
               [&] { rb.sample_windows({.batch = 2, .max_len = 2, .flagged_starts = true}, rng, wb); });
  };
  sample();
  for (int t = 0; t < 5; ++t) {
    const bool end = t == 2;
    rb.push({.obs = obs,
             .action = act,
             .reward = 1.0f,
             .terminated = end,
             .episode_end = end,
             .final_obs = end ? std::span<const float>(fin) : std::span<const float>(),
             .behaviour = beh,
             .flagged = t % 2 == 0});
  }
  check(rb.size() >= 1 && rb.size() <= rb.capacity(), "replay size out of range after pushes");
  sample();
}

void load_replay(const Archive& ar) {
  finerl::ReplayBuffer rb(finerl::fuzz::replay_spec(ar));
  finerl::Rng rng(7);
  const bool loaded = documented("ReplayBuffer::load", [&] { rb.load(ar, "replay"); });
  if (loaded) {
    // save -> load -> save reproduces the same entries.
    Archive a, b;
    rb.save(a, "replay");
    finerl::ReplayBuffer again(rb.spec());
    again.load(a, "replay");
    again.save(b, "replay");
    check(a.serialize() == b.serialize(), "a loaded replay buffer does not save as it loaded");
  }
  use_replay(rb, rng);
}

void load_threshold(const Archive& ar) {
  auto th = finerl::fuzz::make_threshold(ar);
  Archive before;
  th.save(before, "srd");
  if (!documented("SubgoalThreshold::load", [&] { th.load(ar, "srd"); })) {
    Archive after;
    th.save(after, "srd");
    check(before.serialize() == after.serialize(), "a refused SRD checkpoint changed the thresholds");
    return;
  }
  for (double e : th.per_dimension()) check(std::isfinite(e) && e >= 0, "a loaded SRD threshold is not >= 0");
  const std::array<float, 3> goal{0.5f, -0.25f, 1.0f}, achieved{0.4f, -0.2f, 0.75f};
  for (int i = 0; i < 3; ++i) {
    th.push(goal, achieved);
    th.achieved(achieved, goal);
  }
}

void load_metrics(const Archive& ar) {
  finerl::MetricsTable m;
  if (!documented("MetricsTable::load", [&] { m.load(ar, "trainer/metrics"); })) return;
  const std::string csv = m.to_csv();
  m.to_jsonl();
  Archive a;
  m.save(a, "m");
  finerl::MetricsTable back;
  back.load(a, "m");
  check(back.to_csv() == csv, "a loaded metrics table does not save as it loaded");
}

void load_streams(const Archive& ar) {
  for (const char* key : {"trainer/reset_rng", "trainer/eval_rng", "agent/rng/explore", "hrl/rng"}) {
    if (!ar.has(key)) continue;
    finerl::Rng rng;
    if (!documented("Archive::get_rng", [&] { ar.get_rng(key, rng); })) continue;
    rng.normal();
    rng.normal();
    rng.below(10);
    rng.geometric(0.5);
    check(rng.uniform() < 1.0, "a loaded random stream drew a uniform >= 1");
  }
}

void load_components(const Archive& ar) {
  load_replay(ar);
  load_threshold(ar);
  load_metrics(ar);
  load_streams(ar);
}

// Trainer::load_checkpoint reads the file at temp_path(); a fresh run each time, so inputs do not interact.
void load_trainer() {
  auto parts = finerl::fuzz::make_trainer("", 1000);
  documented("Trainer::load_checkpoint", [&] { parts.trainer->load_checkpoint(temp_path()); });
}

bool same_archive(const Archive& a, const Archive& b) {
  if (a.keys() != b.keys()) return false;
  for (const auto& k : a.keys())
    if (a.get_bytes(k) != b.get_bytes(k)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes = finerl::fuzz::as_text(data, size);
  if (bytes.substr(0, 8) == "FINERLAR") {
    Archive mem, file;
    const bool in_memory = documented("Archive::deserialize", [&] { mem = Archive::deserialize(bytes); });
    write_temp(bytes);
    const bool from_file = documented("Archive::read_file", [&] { file = Archive::read_file(temp_path()); });
    check(in_memory == from_file, "Archive::deserialize and Archive::read_file disagree on accepting a file");
    if (in_memory) {
      check(same_archive(mem, file), "Archive::deserialize and Archive::read_file read different entries");
      check(same_archive(mem, Archive::deserialize(mem.serialize())),
            "an accepted archive does not round-trip");
      load_components(mem);
    }
    load_trainer();
    return 0;
  }
  FuzzedDataProvider in(data, size);
  Archive ar;
  for (int i = 0; i < 64 && in.remaining_bytes() > 0; ++i) {
    std::string key = in.ConsumeRandomLengthString(128);
    ar.put_bytes(key, in.ConsumeRandomLengthString(1 << 16));
  }
  const std::string file = ar.serialize();
  Archive back;
  try {
    back = Archive::deserialize(file);
  } catch (const finerl::Error& e) {
    finerl::fuzz::fail(std::string("a serialized archive does not read back: ") + e.what());
  }
  check(same_archive(ar, back), "an archive reads back with other entries");
  load_components(back);
  write_temp(file);
  load_trainer();
  return 0;
}
