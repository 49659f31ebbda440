// finerl render: plays a trained run's deterministic policy and writes an H.264 MP4 (through ffmpeg) and/or
// one frame as PNG. Frames are rendered offscreen (OSMesa) every `stride` env steps so that the video plays
// in real time at no more than --fps frames per second, whatever the time divisor.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/video.hpp"
#include "run_loader.hpp"

namespace finerl::cli {
namespace {

struct RenderArgs {
  std::string run, out, frame, checkpoint = "best";
  int episodes = 1, width = 480, height = 360;
  double fps = 30.0, frame_time = 1.0;
  long long seed = 12345;
};

void check_writable(const std::string& path, const char* flag) {
  const auto parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent))
    throw UsageError(std::string(flag) + " " + path + ": folder " + parent.string() + " does not exist");
}

int run_render(const RenderArgs& a) {
  if (a.out.empty() && a.frame.empty())
    throw UsageError("render needs --out VIDEO.mp4 and/or --frame IMAGE.png");
  if (a.episodes < 1) throw UsageError("--episodes must be >= 1, got " + std::to_string(a.episodes));
  if (a.width < 16 || a.width > 4096 || a.height < 16 || a.height > 4096)
    throw UsageError("--width/--height must be in [16, 4096], got " + std::to_string(a.width) + "x" +
                     std::to_string(a.height));
  if (!(a.fps > 0.0 && a.fps <= 240.0))
    throw UsageError("--fps must be in (0, 240], got " + std::to_string(a.fps));
  if (!(a.frame_time >= 0.0)) throw UsageError("--frame-time must be >= 0 seconds");
  if (!a.out.empty()) {
    check_writable(a.out, "--out");
    if (!ffmpeg_available())
      throw IoError("writing the video " + a.out +
                    " needs ffmpeg, which is not on PATH (apt-get install ffmpeg)");
  }
  if (!a.frame.empty()) check_writable(a.frame, "--frame");

  LoadedRun r = load_run(a.run, a.checkpoint);
  Env& env = *r.env;
  const double dt = env.spec().dt;
  const int stride = std::max(1, static_cast<int>(std::ceil(1.0 / (dt * a.fps) - 1e-9)));
  const double video_fps = 1.0 / (dt * stride);  // real-time playback
  const int frame_step = static_cast<int>(std::lround(a.frame_time / dt));

  // If ffmpeg dies, a write to its pipe must fail with an error message, not kill the process with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  std::optional<VideoWriter> video;
  if (!a.out.empty()) video.emplace(a.out, video_fps);
  Rng seeds = Rng::derive(static_cast<uint64_t>(a.seed), "render-cli");
  std::vector<float> action(env.spec().action.dim());
  std::vector<double> returns;
  Frame frame, still;
  bool still_done = false;
  auto grab = [&](int step, bool last) {
    if (!env.render(a.width, a.height, frame))
      throw EnvError("env " + r.env_name +
                     " cannot render (no offscreen GL context: is libOSMesa installed?)");
    if (video) video->write(frame);
    if (!a.frame.empty() && !still_done && (step >= frame_step || last)) {
      write_png(a.frame, frame);
      still_done = true;
    }
  };
  for (int ep = 0; ep < (video ? a.episodes : 1); ++ep) {
    std::span<const float> obs = env.reset(seeds.derive_seed());
    r.agent->on_episode_start();
    double ret = 0.0;
    int step = 0;
    grab(step, false);
    for (bool done = false; !done && (video || !still_done);) {
      r.agent->act(obs, /*explore=*/false, action);
      const StepResult s = env.step(action);
      obs = s.obs;
      ret += s.reward;
      ++step;
      done = s.terminated || s.truncated;
      if (step % stride == 0 || done) grab(step, done);
    }
    returns.push_back(ret);
  }
  if (video) {
    video->close();
    std::printf("wrote %s: %s on %s (%s checkpoint), %d episode(s), %d frames %dx%d at %.4g fps\n",
                a.out.c_str(), r.algo.c_str(), r.env_name.c_str(), a.checkpoint.c_str(), a.episodes,
                video->frames(), a.width, a.height, video_fps);
    std::string rets;
    for (double x : returns) rets += (rets.empty() ? "" : ", ") + std::to_string(x);
    std::printf("returns: [%s]\n", rets.c_str());
  }
  if (!a.frame.empty()) std::printf("wrote %s (%dx%d)\n", a.frame.c_str(), a.width, a.height);
  return 0;
}

const CommandRegistrar reg{
    {"render", "Render a trained run's deterministic policy to MP4 / PNG", 30, [](CLI::App& sub) {
       auto a = std::make_shared<RenderArgs>();
       sub.add_option("--run", a->run, "Run folder")->required();
       sub.add_option("--out", a->out, "Output video (H.264 MP4, needs ffmpeg)");
       sub.add_option("--episodes", a->episodes, "Episodes in the video");
       sub.add_option("--checkpoint", a->checkpoint, "best | latest")
           ->check(CLI::IsMember({"best", "latest"}));
       sub.add_option("--frame", a->frame,
                      "Also write one frame (PNG), taken --frame-time seconds into episode 1");
       sub.add_option("--frame-time", a->frame_time,
                      "Physical time of the --frame image in seconds (default 1)");
       sub.add_option("--width", a->width, "Frame width in pixels (default 480)");
       sub.add_option("--height", a->height, "Frame height in pixels (default 360)");
       sub.add_option("--fps", a->fps,
                      "Highest video frame rate; frames are taken every k env steps (default 30)");
       sub.add_option("--seed", a->seed, "Seed of the episode resets");
       return std::function<int()>([a] { return run_render(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
