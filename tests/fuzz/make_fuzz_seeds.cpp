// Writes the generated seeds of tests/fuzz/corpus (docs/testing.md, "Fuzzing"): a real checkpoint of a short
// random-agent Pendulum run and its metrics.csv + status.json, an archive with every torch-free component
// (replay buffer, SRD thresholds, metrics table, random streams), both also as (key, value) blobs for the
// `checkpoint` target's second way in, and near misses of each. Usage: make_fuzz_seeds <corpus dir>.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "checkpoint_setup.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/train/metrics.hpp"

namespace {

namespace fs = std::filesystem;
using finerl::Archive;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::printf("%s: %zu bytes\n", p.string().c_str(), bytes.size());
}

// The encoding FuzzedDataProvider::ConsumeRandomLengthString reads back: '\' doubled, "\ " ends a string.
std::string blob_string(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '\\' ? std::string("\\\\") : std::string(1, c);
  return out + "\\ ";
}
std::string as_blobs(const Archive& ar) {
  std::string out;
  for (const auto& k : ar.keys()) out += blob_string(k) + blob_string(ar.get_bytes(k));
  return out;
}

Archive components(const Archive& trainer_checkpoint) {
  Archive ar;
  finerl::ReplaySpec spec{
      .capacity = 8, .obs_dim = 3, .act_dim = 2, .behaviour_dim = 1, .final_obs_capacity = 4};
  finerl::ReplayBuffer rb(spec);
  for (int t = 0; t < 11; ++t) {  // wraps around the ring; three episode ends
    const std::vector<float> obs{0.1f * t, -0.2f * t, 1.0f}, act{0.5f, -0.5f}, beh{0.25f * t};
    const std::vector<float> fin{9.0f, 9.0f, 9.0f};
    const bool end = t % 4 == 3;
    rb.push({.obs = obs,
             .action = act,
             .reward = static_cast<float>(t),
             .terminated = end && t < 5,
             .episode_end = end,
             .final_obs = end ? std::span<const float>(fin) : std::span<const float>(),
             .behaviour = beh,
             .flagged = t % 3 != 0});
  }
  rb.save(ar, "replay");
  Archive srd_source;
  srd_source.put_string("srd/mode", "asrd");
  srd_source.put<int64_t>("srd/window", 4);
  auto th = finerl::fuzz::make_threshold(srd_source);
  const std::vector<float> goal{0.5f, -0.25f, 1.0f}, achieved{0.4f, -0.2f, 0.75f};
  for (int i = 0; i < 6; ++i) th.push(goal, achieved);
  th.save(ar, "srd");
  for (const auto& k : trainer_checkpoint.keys())
    if (k.rfind("trainer/metrics/", 0) == 0 || k.find("rng") != std::string::npos)
      ar.put_bytes(k, trainer_checkpoint.get_bytes(k));
  return ar;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds <corpus dir>\n");
    return 2;
  }
  const fs::path corpus = argv[1];
  for (const char* t : {"checkpoint", "metrics"}) fs::create_directories(corpus / t);
  const fs::path run = fs::temp_directory_path() / "finerl-fuzz-seed-run";
  fs::remove_all(run);
  fs::create_directories(run / "checkpoints");
  {
    auto parts = finerl::fuzz::make_trainer(run.string(), 250);
    parts.trainer->run();
  }
  const std::string ckpt = read(run / "checkpoints" / "latest.ckpt");
  const Archive trainer = Archive::deserialize(ckpt);
  write(corpus / "checkpoint" / "trainer.ckpt", ckpt);
  write(corpus / "checkpoint" / "trainer.blobs", as_blobs(trainer));
  const Archive all = components(trainer);
  const std::string all_file = all.serialize();
  write(corpus / "checkpoint" / "components.ckpt", all_file);
  write(corpus / "checkpoint" / "components.blobs", as_blobs(all));
  // Near misses: a torn file, a flipped payload byte (checksum), a newer format version.
  write(corpus / "checkpoint" / "near-truncated.ckpt", all_file.substr(0, all_file.size() - 7));
  std::string flipped = all_file;
  flipped[flipped.size() / 2] ^= 0x20;
  write(corpus / "checkpoint" / "near-checksum.ckpt", flipped);
  std::string version = all_file;
  version[8] = 2;
  write(corpus / "checkpoint" / "near-version.ckpt", version);
  // ... and blobs that are valid framing but inconsistent state.
  Archive bad = all;
  bad.put<int64_t>("replay/size", 9);  // > capacity
  bad.put<int64_t>("srd/count", 5);    // > window
  bad.put_vector<double>("trainer/metrics/values", {1.0});
  write(corpus / "checkpoint" / "near-inconsistent.blobs", as_blobs(bad));

  const std::string csv = read(run / "metrics.csv");
  write(corpus / "metrics" / "random-pendulum.csv", csv + std::string(1, '\0') + read(run / "status.json"));
  write(corpus / "metrics" / "torn-last-line.csv", csv + csv.substr(0, csv.find(',') + 1));
  fs::remove_all(run);
  return 0;
}
