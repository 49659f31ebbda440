// Archive: round trips, and every way a checkpoint file can be wrong is detected with a CheckpointError.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "finerl/core/archive.hpp"

namespace finerl {
namespace {

namespace fs = std::filesystem;

std::string checkpoint_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a CheckpointError";
  return "";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void write_all(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size()));
}

struct Pod {
  int32_t a;
  double b;
};

Archive sample() {
  Archive a;
  a.put<int64_t>("train/step", 123456789);
  a.put<Pod>("pod", Pod{-3, 2.5});
  a.put_vector<float>("replay/obs", {1.f, -2.f, 3.5f});
  a.put_string("config", "train:\n  steps: 10\n");
  a.put_bytes("empty", "");
  Rng r(5);
  r.normal();
  a.put_rng("rng/explore", r);
  return a;
}

class ArchiveFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("finerl_test_archive_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    path_ = (dir_ / "ckpt.bin").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string path_;
};

TEST(Archive, SerializeDeserializeKeepsEveryValueTypeAndRngStream) {
  const Archive a = sample();
  const Archive b = Archive::deserialize(a.serialize());
  EXPECT_EQ(b.keys(), a.keys());
  EXPECT_EQ(b.get<int64_t>("train/step"), 123456789);
  EXPECT_EQ(b.get<Pod>("pod").a, -3);
  EXPECT_EQ(b.get<Pod>("pod").b, 2.5);
  EXPECT_EQ(b.get_vector<float>("replay/obs"), (std::vector<float>{1.f, -2.f, 3.5f}));
  EXPECT_EQ(b.get_string("config"), "train:\n  steps: 10\n");
  EXPECT_EQ(b.get_bytes("empty"), "");
  std::vector<float> into(3);
  b.get_into<float>("replay/obs", into);
  EXPECT_EQ(into[2], 3.5f);
  Rng r(0), ref(5);
  ref.normal();
  b.get_rng("rng/explore", r);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(r.normal(), ref.normal());
  EXPECT_TRUE(b.has("pod"));
  EXPECT_FALSE(b.has("nope"));
  EXPECT_EQ(Archive::deserialize(Archive().serialize()).keys().size(), 0u);
}

TEST(Archive, MissingKeyAndSizeMismatch) {
  const Archive a = sample();
  EXPECT_EQ(checkpoint_error([&] { a.get_bytes("agent/actor"); }),
            "archive has no entry 'agent/actor' (incompatible or incomplete checkpoint)");
  EXPECT_EQ(checkpoint_error([&] { a.get<int32_t>("train/step"); }),
            "archive entry 'train/step' has 8 bytes, expected 4 (mismatched checkpoint)");
  std::vector<float> wrong(4);
  EXPECT_EQ(checkpoint_error([&] { a.get_into<float>("replay/obs", wrong); }),
            "archive entry 'replay/obs' has 12 bytes, expected 16 (mismatched checkpoint)");
  EXPECT_NE(checkpoint_error([&] { a.get_vector<double>("replay/obs"); }).find("mismatched"),
            std::string::npos);
}

TEST_F(ArchiveFiles, FileRoundTripAndAtomicWrite) {
  sample().write_file(path_);
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));
  const Archive b = Archive::read_file(path_);
  EXPECT_EQ(b.keys(), sample().keys());
  EXPECT_EQ(b.get<int64_t>("train/step"), 123456789);
  // Overwriting an existing checkpoint replaces it whole and leaves no temp file.
  Archive c;
  c.put<int>("x", 1);
  c.write_file(path_);
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));
  EXPECT_EQ(Archive::read_file(path_).keys(), std::vector<std::string>{"x"});
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"ckpt.bin"});
}

TEST_F(ArchiveFiles, TruncatedFileIsRejectedNamingThePathAndTruncation) {
  sample().write_file(path_);
  const std::string data = read_all(path_);
  for (size_t keep : {data.size() - 1, data.size() / 2, size_t{20}, size_t{4}}) {
    write_all(path_, data.substr(0, keep));
    const std::string m = checkpoint_error([&] { Archive::read_file(path_); });
    EXPECT_NE(m.find("checkpoint '" + path_ + "'"), std::string::npos) << m;
    EXPECT_TRUE(m.find("truncated") != std::string::npos || m.find("bad magic") != std::string::npos) << m;
  }
  write_all(path_, data.substr(0, data.size() - 1));
  EXPECT_NE(checkpoint_error([&] { Archive::read_file(path_); }).find("truncated"), std::string::npos);
}

TEST_F(ArchiveFiles, FlippedByteFailsTheChecksum) {
  sample().write_file(path_);
  std::string data = read_all(path_);
  data[data.size() - 3] ^= 0x10;
  write_all(path_, data);
  EXPECT_EQ(checkpoint_error([&] { Archive::read_file(path_); }),
            "checkpoint '" + path_ + "': checksum mismatch (corrupt file)");
}

TEST_F(ArchiveFiles, BadMagicAndWrongVersion) {
  std::string data = sample().serialize();
  std::string bad = data;
  bad[0] = 'X';
  write_all(path_, bad);
  EXPECT_EQ(checkpoint_error([&] { Archive::read_file(path_); }),
            "checkpoint '" + path_ + "': not a finerl archive (bad magic)");
  std::string v = data;
  const uint32_t other = Archive::kFormatVersion + 1;
  std::memcpy(v.data() + 8, &other, 4);
  write_all(path_, v);
  EXPECT_EQ(checkpoint_error([&] { Archive::read_file(path_); }),
            "checkpoint '" + path_ + "': format version " + std::to_string(other) +
                ", this build reads version " + std::to_string(Archive::kFormatVersion));
  write_all(path_, "");
  EXPECT_NE(checkpoint_error([&] { Archive::read_file(path_); }).find("bad magic"), std::string::npos);
  EXPECT_EQ(checkpoint_error([&] { Archive::read_file((dir_ / "missing").string()); }),
            "cannot open checkpoint '" + (dir_ / "missing").string() + "'");
  EXPECT_EQ(checkpoint_error([&] { Archive::read_file(dir_.string()); }),
            "checkpoint '" + dir_.string() + "' is not a regular file");
}

// A length field larger than the rest of the payload is reported before anything is allocated for it (the
// file is parsed entry by entry, so an absurd length must not turn into an absurd allocation).
TEST_F(ArchiveFiles, CorruptLengthFieldIsReportedBeforeAllocating) {
  Archive a;
  a.put_string("k", "value");
  std::string data = a.serialize();
  const size_t value_len_at = 36 + 8 + 1;  // header 36 | key_len u64 | "k" | value_len u64 | "value"
  uint64_t stored = 0;
  std::memcpy(&stored, data.data() + value_len_at, 8);
  ASSERT_EQ(stored, 5u);
  const uint64_t huge = uint64_t{1} << 60;
  std::memcpy(data.data() + value_len_at, &huge, 8);
  write_all(path_, data);
  const std::string tail = ": corrupt file (an entry of 1152921504606846976 bytes, 5 payload bytes left)";
  EXPECT_EQ(checkpoint_error([&] { Archive::read_file(path_); }), "checkpoint '" + path_ + "'" + tail);
  EXPECT_EQ(checkpoint_error([&] { Archive::deserialize(data, "mem"); }), "mem" + tail);
  // A smaller wrong length parses into garbage entries, which the checksum then rejects.
  const uint64_t small = 2;
  std::memcpy(data.data() + value_len_at, &small, 8);
  EXPECT_EQ(checkpoint_error([&] { Archive::deserialize(data, "mem"); }),
            "mem: checksum mismatch (corrupt file)");
}

TEST_F(ArchiveFiles, UnwritableDirectoryIsAnIoError) {
  EXPECT_THROW(sample().write_file((dir_ / "no" / "such" / "dir" / "x.bin").string()), IoError);
}

// A write that fails midway (a full disk; the file size limit stands in for one: writes past it fail with
// EFBIG) leaves the previous file intact and no temp file behind.
TEST_F(ArchiveFiles, FailedWriteKeepsTheOldFileAndRemovesTheTempFile) {
  sample().write_file(path_);
  const auto before = fs::file_size(path_);
  Archive big;
  big.put_string("blob", std::string(1 << 20, 'x'));
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    big.write_file(path_);
  } catch (const IoError&) {
    threw = true;
  }
  bool threw_text = false;
  try {
    write_file_atomic(path_ + ".txt", std::string(1 << 20, 'y'));
  } catch (const IoError&) {
    threw_text = true;
  }
  setrlimit(RLIMIT_FSIZE, &old);
  EXPECT_TRUE(threw);
  EXPECT_TRUE(threw_text);
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));
  EXPECT_FALSE(fs::exists(path_ + ".txt.tmp"));
  EXPECT_FALSE(fs::exists(path_ + ".txt"));
  EXPECT_EQ(fs::file_size(path_), before);
  EXPECT_EQ(Archive::read_file(path_).keys(), sample().keys());
}

}  // namespace
}  // namespace finerl

// Inputs the `checkpoint` fuzz target found (docs/testing.md, "Fuzzing"): a stream state with a spare flag byte
// other than 0 or 1 (undefined behaviour when read as a bool), and the all-zero generator state, from which
// normal() never returns.
TEST(Archive, GetRngRefusesStatesNoStreamCanHave) {
  finerl::Archive ar;
  finerl::Rng r(5);
  r.normal();  // has a spare value
  ar.put_rng("ok", r);
  std::string bytes = ar.get_bytes("ok");
  auto bad = [&](std::string b) {
    ar.put_bytes("bad", std::move(b));
    finerl::Rng out(1);
    try {
      ar.get_rng("bad", out);
    } catch (const finerl::CheckpointError& e) {
      EXPECT_EQ(out.state().s, finerl::Rng(1).state().s);  // unchanged
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string flag = bytes;
  flag[offsetof(finerl::RngState, has_spare)] = 2;
  EXPECT_NE(bad(flag).find("'bad' is not a random-stream state (spare flag byte 2"), std::string::npos);
  std::string zero = bytes;
  std::fill(zero.begin(), zero.begin() + 32, '\0');
  EXPECT_NE(bad(zero).find("all-zero generator state"), std::string::npos);
  std::string spare = bytes;
  const double nan = std::nan("");
  std::memcpy(spare.data() + offsetof(finerl::RngState, spare_normal), &nan, sizeof nan);
  EXPECT_NE(bad(spare).find("non-finite spare normal value"), std::string::npos);
  EXPECT_NE(bad(bytes.substr(1)).find("has 47 bytes, expected 48"), std::string::npos);
  finerl::Rng copy;
  ar.get_rng("ok", copy);
  EXPECT_EQ(copy.normal(), r.normal());
}

TEST(ArchiveStreaming, WriteFileProducesExactlyTheSerializedBytes) {
  finerl::Archive ar;
  ar.put_string("b/key", std::string(100000, 'x'));
  ar.put<double>("a", 3.5);
  ar.put_vector<float>("c", std::vector<float>{1.f, 2.f, 3.f});
  const std::string path = ::testing::TempDir() + "/finerl_stream.ar";
  ar.write_file(path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  EXPECT_EQ(bytes.str(), ar.serialize());
  EXPECT_EQ(finerl::Archive::read_file(path).get<double>("a"), 3.5);
}
