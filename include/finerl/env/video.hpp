#pragma once
// Writing rendered frames: H.264 MP4 through an ffmpeg child process, and single frames as PNG.
#include <cstdio>
#include <string>

#include "finerl/env/env.hpp"

namespace finerl {

// True when an executable `ffmpeg` is on PATH.
bool ffmpeg_available();

// Pipes raw RGB frames into `ffmpeg -c:v libx264 -pix_fmt yuv420p` (odd sizes are padded to even). All frames
// must have the size of the first. Throws IoError when ffmpeg is missing or fails.
class VideoWriter {
 public:
  VideoWriter(std::string path, double fps);
  ~VideoWriter();  // finishes the file (errors are swallowed here: call close() to see them)
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  void write(const Frame& frame);
  void close();  // waits for ffmpeg; throws IoError if it failed
  int frames() const { return frames_; }

 private:
  std::string path_;
  double fps_;
  FILE* pipe_ = nullptr;
  int width_ = 0, height_ = 0, frames_ = 0;
};

// Writes an 8-bit RGB PNG (zlib-compressed when finerl was built with zlib, else stored deflate blocks).
void write_png(const std::string& path, const Frame& frame);

}  // namespace finerl
