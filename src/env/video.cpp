// Video and PNG output for rendered frames.
#include "finerl/env/video.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "finerl/core/error.hpp"

#ifdef FINERL_HAVE_ZLIB
#include <zlib.h>
#endif

namespace finerl {
namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void check_frame(const Frame& f) {
  if (f.width <= 0 || f.height <= 0 || f.rgb.size() != static_cast<size_t>(f.width) * f.height * 3)
    throw IoError("frame of " + std::to_string(f.width) + "x" + std::to_string(f.height) + " holds " +
                  std::to_string(f.rgb.size()) + " bytes, expected width*height*3");
}

// --- PNG pieces: CRC-32 (chunks) and, without zlib, Adler-32 + stored deflate blocks ---
uint32_t crc32_of(const uint8_t* p, size_t n, uint32_t crc = 0) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void put_chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  put_u32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put_u32(out, crc32_of(out.data() + start, out.size() - start));
}

std::vector<uint8_t> zlib_stream(const std::vector<uint8_t>& raw) {
#ifdef FINERL_HAVE_ZLIB
  uLongf len = compressBound(raw.size());
  std::vector<uint8_t> z(len);
  if (compress2(z.data(), &len, raw.data(), raw.size(), 6) != Z_OK)
    throw IoError("PNG: zlib compression failed");
  z.resize(len);
  return z;
#else
  std::vector<uint8_t> z = {0x78, 0x01};  // zlib header, no compression
  size_t pos = 0;
  do {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    const bool last = pos + n == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(static_cast<uint8_t>(n & 0xFF));
    z.push_back(static_cast<uint8_t>(n >> 8));
    z.push_back(static_cast<uint8_t>(~n & 0xFF));
    z.push_back(static_cast<uint8_t>((~n >> 8) & 0xFF));
    z.insert(z.end(), raw.begin() + pos, raw.begin() + pos + n);
    pos += n;
  } while (pos < raw.size());
  uint32_t a = 1, b = 0;
  for (uint8_t c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  put_u32(z, (b << 16) | a);
  return z;
#endif
}

}  // namespace

bool ffmpeg_available() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((dir + "/ffmpeg").c_str(), X_OK) == 0) return true;
  return false;
}

VideoWriter::VideoWriter(std::string path, double fps) : path_(std::move(path)), fps_(fps) {
  if (!ffmpeg_available())
    throw IoError("writing " + path_ +
                  " needs ffmpeg, which is not on PATH (install it: apt-get install ffmpeg)");
  if (!(fps_ > 0.0)) throw IoError("video fps = " + std::to_string(fps_) + ": must be > 0");
}

void VideoWriter::write(const Frame& frame) {
  check_frame(frame);
  if (!pipe_) {
    width_ = frame.width;
    height_ = frame.height;
    std::ostringstream cmd;
    cmd.precision(10);
    cmd << "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " << width_ << "x" << height_
        << " -framerate " << fps_
        << " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -crf 23 "
        << shell_quote(path_);
    pipe_ = popen(cmd.str().c_str(), "w");
    if (!pipe_) throw IoError("cannot start ffmpeg for " + path_);
  }
  if (frame.width != width_ || frame.height != height_)
    throw IoError("video " + path_ + ": frame " + std::to_string(frames_) + " is " +
                  std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", the video is " +
                  std::to_string(width_) + "x" + std::to_string(height_));
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    throw IoError("video " + path_ + ": ffmpeg stopped accepting frames");
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) {
    if (frames_ == 0) throw IoError("video " + path_ + ": no frames were written");
    return;
  }
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw IoError("ffmpeg failed writing " + path_ + " (exit status " + std::to_string(status) + ")");
}

VideoWriter::~VideoWriter() {
  if (pipe_) pclose(pipe_);
}

void write_png(const std::string& path, const Frame& frame) {
  check_frame(frame);
  const size_t row = static_cast<size_t>(frame.width) * 3;
  std::vector<uint8_t> raw;
  raw.reserve((row + 1) * frame.height);
  for (int y = 0; y < frame.height; ++y) {
    raw.push_back(0);  // filter type: none
    raw.insert(raw.end(), frame.rgb.begin() + row * y, frame.rgb.begin() + row * (y + 1));
  }
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> ihdr;
  put_u32(ihdr, static_cast<uint32_t>(frame.width));
  put_u32(ihdr, static_cast<uint32_t>(frame.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, no filter, no interlace
  put_chunk(png, "IHDR", ihdr);
  put_chunk(png, "IDAT", zlib_stream(raw));
  put_chunk(png, "IEND", {});
  std::ofstream f(path, std::ios::binary);
  if (!f) throw IoError("cannot write " + path);
  f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!f) throw IoError("cannot write " + path);
}

}  // namespace finerl
