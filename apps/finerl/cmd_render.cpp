// finerl render: plays a trained run's deterministic policy (test episodes, as evaluate_policy runs them) and
// writes an H.264 MP4 (through ffmpeg) and/or one frame as PNG; goal tasks show the agent's live subgoals.
// Frames are rendered offscreen (OSMesa) every `stride` env steps so that the video plays in real time at no
// more than --fps frames per second, whatever the time divisor.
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
#include "help_text.hpp"
#include "output_check.hpp"
#include "returns_text.hpp"
#include "run_loader.hpp"

namespace finerl::cli {
namespace {

struct RenderArgs {
  std::string run, out, frame, checkpoint = "best";
  int episodes = 1, width = 480, height = 360;
  double fps = 30.0, frame_time = 1.0;
  long long seed = 12345;
  const CLI::Option* frame_time_option = nullptr;  // to tell an explicit --frame-time from the default
  bool frame_time_given() const { return frame_time_option && frame_time_option->count() > 0; }
};

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g s", s);
  return buf;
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
  const int limit = env.spec().max_episode_steps;  // 0: none
  if (!a.frame.empty() && a.frame_time_given() && limit > 0 && frame_step > limit)
    throw UsageError("--frame-time " + seconds(a.frame_time) +
                     " is past the end of the episode: " + r.env_name + " episodes last " +
                     seconds(limit * dt) + " (" + std::to_string(limit) + " steps of " + seconds(dt) + ")");

  // If ffmpeg dies, a write to its pipe must fail with an error message, not kill the process with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  std::optional<VideoWriter> video;
  if (!a.out.empty()) video.emplace(a.out, video_fps);
  Rng seeds = Rng::derive(static_cast<uint64_t>(a.seed), "render-cli");
  std::vector<float> action(env.spec().action.dim());
  std::vector<double> returns;
  Frame frame;
  bool still_done = a.frame.empty();
  std::string still_note;
  // Video frames every `stride` steps and at the episode's end; the still at frame_step of episode 1 (or at
  // its end when it ends sooner: an error for an explicit --frame-time, the last frame for the default).
  auto grab = [&](int step, bool done) {
    const bool video_frame = video && (step % stride == 0 || done);
    const bool still_frame = !still_done && (step >= frame_step || done);
    if (!video_frame && !still_frame) return;
    // A hierarchy's live subgoals are drawn in (goal tasks; other envs ignore them, flat agents have none).
    if (!env.render_with_subgoals(a.width, a.height, r.agent->test_subgoals(), frame))
      throw EnvError("env " + r.env_name +
                     " cannot render (no offscreen GL context: is libOSMesa installed?)");
    if (video_frame) video->write(frame);
    if (!still_frame) return;
    if (step < frame_step) {
      const std::string ended = "episode 1 ended after " + seconds(step * dt) + " (" + std::to_string(step) +
                                " steps), before " + seconds(a.frame_time);
      if (a.frame_time_given()) {
        if (video) {
          video.reset();  // finish ffmpeg, then drop the partial video
          std::error_code ec;
          std::filesystem::remove(a.out, ec);
        }
        throw UsageError("--frame-time " + seconds(a.frame_time) +
                         " is past the end of the episode: " + ended + "; nothing written");
      }
      still_note = " (" + ended + ": its last frame)";
    }
    write_png(a.frame, frame);
    still_done = true;
  };
  for (int ep = 0; ep < (video ? a.episodes : 1); ++ep) {
    std::span<const float> obs = env.reset(seeds.derive_seed());
    r.agent->on_test_episode_start();  // a test episode, as in evaluate_policy (train/evaluate.hpp)
    double ret = 0.0;
    int step = 0;
    grab(step, false);
    for (bool done = false; !done && (video || !still_done);) {
      r.agent->act(obs, /*explore=*/false, action);
      const StepResult s = env.step(action);
      obs = s.obs;
      ret += s.reward;
      ++step;
      // The agent may end the episode itself (a hierarchy whose top level spent its subgoal budget).
      const bool agent_ended = r.agent->observe_test(obs, s.terminated, s.truncated);
      done = s.terminated || s.truncated || agent_ended;
      grab(step, done);
    }
    returns.push_back(ret);
  }
  if (video) {
    video->close();
    std::printf("wrote %s: %s on %s (%s checkpoint), %d episode(s), %d frames %dx%d at %.4g fps\n",
                a.out.c_str(), r.algo.c_str(), r.env_name.c_str(), a.checkpoint.c_str(), a.episodes,
                video->frames(), a.width, a.height, video_fps);
    std::printf("returns: [%s]\n", format_returns(returns).c_str());
  }
  if (!a.frame.empty())
    std::printf("wrote %s (%dx%d)%s\n", a.frame.c_str(), a.width, a.height, still_note.c_str());
  return 0;
}

const CommandRegistrar reg{
    {"render", "Render a trained run's deterministic policy to MP4 / PNG", 30, [](CLI::App& sub) {
       auto a = std::make_shared<RenderArgs>();
       sub.add_option("--run", a->run, "Run folder")->required();
       sub.add_option("--out", a->out, "Output video (H.264 MP4, needs ffmpeg) [default: none]");
       sub.add_option("--episodes", a->episodes, with_default("Episodes in the video", a->episodes));
       sub.add_option("--checkpoint", a->checkpoint, with_default("best | latest", a->checkpoint))
           ->check(CLI::IsMember({"best", "latest"}));
       sub.add_option(
           "--frame", a->frame,
           "Also write one frame (PNG), taken --frame-time seconds into episode 1 [default: none]");
       a->frame_time_option = sub.add_option(
           "--frame-time", a->frame_time,
           with_default(
               "Physical time of the --frame image in seconds; past the episode's end it is an error "
               "(the default takes the last frame of a shorter episode)",
               a->frame_time));
       sub.add_option("--width", a->width, with_default("Frame width in pixels", a->width));
       sub.add_option("--height", a->height, with_default("Frame height in pixels", a->height));
       sub.add_option("--fps", a->fps,
                      with_default("Highest video frame rate; frames are taken every k env steps", a->fps));
       sub.add_option("--seed", a->seed, with_default("Seed of the episode resets", a->seed));
       return std::function<int()>([a] { return run_render(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
