// Offscreen rendering (OSMesa), PNG and MP4 output.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/video.hpp"

#ifdef FINERL_HAVE_ZLIB
#include <zlib.h>
#endif

namespace finerl::test {
namespace {

double pixel_variance(const Frame& f, int row0, int row1) {
  double s = 0, s2 = 0;
  size_t n = 0;
  for (int y = row0; y < row1; ++y)
    for (int x = 0; x < f.width * 3; ++x) {
      const double v = f.rgb[static_cast<size_t>(y) * f.width * 3 + x];
      s += v, s2 += v * v, ++n;
    }
  return s2 / n - (s / n) * (s / n);
}

std::filesystem::path temp_dir() {
  auto p = std::filesystem::temp_directory_path() / ("finerl_test_mujoco_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}

TEST(MujocoRender, FrameHasRequestedSizeAndIsNotBlank) {
  auto env = make_half_cheetah();
  env->reset(0);
  Frame f;
  ASSERT_TRUE(env->render(96, 64, f)) << "offscreen rendering unavailable (OSMesa)";
  EXPECT_EQ(f.width, 96);
  EXPECT_EQ(f.height, 64);
  ASSERT_EQ(f.rgb.size(), 96u * 64u * 3u);
  EXPECT_GT(pixel_variance(f, 0, 64), 100.0);
  // Rows top to bottom: the sky (a smooth gradient) is at the top, the checker floor at the bottom.
  EXPECT_LT(pixel_variance(f, 0, 8), pixel_variance(f, 56, 64));
  // A new size recreates the buffers; the robot moves between frames.
  Frame g;
  ASSERT_TRUE(env->render(80, 60, g));
  EXPECT_EQ(g.width, 80);
  EXPECT_EQ(g.height, 60);
  Frame h1, h2;
  ASSERT_TRUE(env->render(80, 60, h1));
  for (int k = 0; k < 10; ++k) env->step(std::vector<float>(6, 1.0f));
  ASSERT_TRUE(env->render(80, 60, h2));
  EXPECT_NE(h1.rgb, h2.rgb);
}

TEST(MujocoRender, EveryTaskRenders) {
  for (const auto& task : all_tasks()) {
    SCOPED_TRACE(task.name);
    auto env = task.make({});
    env->reset(0);
    Frame f;
    ASSERT_TRUE(env->render(64, 48, f));
    EXPECT_GT(pixel_variance(f, 0, 48), 100.0);
  }
}

uint32_t be32(const std::vector<uint8_t>& b, size_t i) {
  return (uint32_t{b[i]} << 24) | (uint32_t{b[i + 1]} << 16) | (uint32_t{b[i + 2]} << 8) | b[i + 3];
}

TEST(MujocoRender, PngRoundTrip) {
  Frame f{5, 3, {}};
  for (int i = 0; i < 5 * 3 * 3; ++i) f.rgb.push_back(static_cast<uint8_t>(i * 7));
  const auto path = temp_dir() / "f.png";
  write_png(path.string(), f);
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(b.size(), 8u + 25u);
  EXPECT_EQ(0, std::memcmp(b.data(), "\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(0, std::memcmp(b.data() + 12, "IHDR", 4));
  EXPECT_EQ(be32(b, 16), 5u);
  EXPECT_EQ(be32(b, 20), 3u);
  const size_t idat_len = be32(b, 33);
  EXPECT_EQ(0, std::memcmp(b.data() + 37, "IDAT", 4));
#ifdef FINERL_HAVE_ZLIB
  // CRC of IDAT, and the inflated image equals the frame with a 0 filter byte per row.
  EXPECT_EQ(be32(b, 41 + idat_len), crc32(crc32(0, b.data() + 37, 4), b.data() + 41, idat_len));
  std::vector<uint8_t> raw(3 * (1 + 15));
  uLongf raw_len = raw.size();
  ASSERT_EQ(uncompress(raw.data(), &raw_len, b.data() + 41, idat_len), Z_OK);
  ASSERT_EQ(raw_len, raw.size());
  for (int y = 0; y < 3; ++y) {
    EXPECT_EQ(raw[y * 16], 0);
    EXPECT_EQ(0, std::memcmp(raw.data() + y * 16 + 1, f.rgb.data() + y * 15, 15));
  }
#endif
  EXPECT_THROW(write_png(path.string(), Frame{4, 4, {}}), IoError);
}

TEST(MujocoRender, Mp4ThroughFfmpeg) {
  if (!ffmpeg_available()) GTEST_SKIP() << "ffmpeg not installed";
  auto env = make_hopper();
  env->reset(0);
  const auto path = temp_dir() / "v.mp4";
  VideoWriter video(path.string(), 25.0);
  Frame f;
  for (int k = 0; k < 8; ++k) {
    env->step(std::vector<float>(3, 0.5f));
    ASSERT_TRUE(env->render(65, 49, f));  // odd size: padded to even for yuv420p
    video.write(f);
  }
  video.close();
  EXPECT_EQ(video.frames(), 8);
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 500u);
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=codec_name,nb_read_frames "
      "-of csv=p=0 '" +
      path.string() + "' > '" + (temp_dir() / "probe.txt").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream probe(temp_dir() / "probe.txt");
  std::string line;
  std::getline(probe, line);
  EXPECT_EQ(line, "h264,8");
}

TEST(MujocoRender, MissingFfmpegIsAClearError) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent", 1);
  try {
    VideoWriter v((temp_dir() / "x.mp4").string(), 30.0);
    setenv("PATH", saved.c_str(), 1);
    FAIL() << "no error without ffmpeg";
  } catch (const IoError& e) {
    setenv("PATH", saved.c_str(), 1);
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
  }
}

}  // namespace
}  // namespace finerl::test
