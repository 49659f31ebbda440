// A real-time control loop around an exported policy header (docs/deploy.md, "A real-time control loop").
//
// The policy is a header written by `finerl export --format header` (FINERL_POLICY_HEADER, generated at build
// time). A dedicated control thread wakes at absolute deadlines start + k T (std::this_thread::sleep_until: no
// drift), reads the observation, computes the action with the header's forward() and applies it to the plant,
// here the MuJoCo task the policy was trained on, stepped once per tick. The plant's states are recorded so
// that a video can be rendered after the loop without disturbing its timing.
//
// Per tick it measures
//   wake-up lateness  now - deadline after sleep_until returns (the OS's part)
//   policy latency    forward() alone
//   tick latency      deadline -> action applied and the plant stepped (everything the tick does)
//   work CPU time     the thread's CPU time for the tick's work (CLOCK_THREAD_CPUTIME_ID)
// and counts a deadline miss when a tick's work ends after the next deadline (the missed ticks are skipped,
// not run in a burst). A miss whose work took more CPU time than the period is the loop's own fault
// ("compute misses"); the others are the machine's (the thread was not running: preempted or woken late).
//
//   control_loop [--seconds S] [--rate HZ] [--video OUT.mp4] [--seed N] [--check]
// --rate defaults to the policy's control rate (1 / kControlPeriod); at another rate the simulated time runs at
// rate x period of real time. --check exits 1 on any compute miss, on misses in more than 5 % of the ticks (a
// machine too busy to say anything), or when FINERL_RT_STRICT=1 on any miss at all.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "finerl/env/env.hpp"
#include "finerl/env/video.hpp"
#include FINERL_POLICY_HEADER

namespace {

namespace policy = finerl_policy;
using Clock = std::chrono::steady_clock;

struct Options {
  double seconds = 5.0, rate = 0.0;
  std::string video;
  unsigned long long seed = 0;
  bool check = false;
};

struct Tick {
  double wake_late_us = 0, policy_us = 0, tick_us = 0, work_cpu_us = 0;
};

struct LoopResult {
  std::vector<Tick> ticks;
  std::vector<std::vector<double>> states;  // plant state after each tick (for the video)
  long misses = 0, compute_misses = 0, skipped = 0, episodes = 1;
  double sim_time = 0.0, wall_s = 0.0;
};

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

double us(Clock::duration d) {
  return std::chrono::duration<double, std::micro>(d).count();
}

// The control thread's body. Its buffers are allocated before the first deadline; only recording the plant's
// state for --video allocates (one small vector per tick).
void control_loop(finerl::Env& env, const Options& o, LoopResult& r, bool record_states) {
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate));
  const auto n = static_cast<long>(std::llround(o.seconds * o.rate));
  r.ticks.reserve(static_cast<size_t>(n));
  if (record_states) r.states.reserve(static_cast<size_t>(n));
  float obs[policy::kObsDim], action[policy::kActDim];
  auto copy_obs = [&](std::span<const float> s) { std::copy(s.begin(), s.end(), obs); };
  copy_obs(env.reset(o.seed));
  const auto start = Clock::now() + std::chrono::milliseconds(20);  // let the thread settle
  long k = 0;
  while (k < n) {
    const auto deadline = start + k * period;
    std::this_thread::sleep_until(deadline);
    const auto woke = Clock::now();
    const double cpu0 = thread_cpu_us();
    policy::forward(obs, action);
    const auto acted = Clock::now();
    const auto step = env.step(std::span<const float>(action, policy::kActDim));
    r.sim_time += env.spec().dt;
    if (step.terminated || step.truncated) {
      copy_obs(env.reset(o.seed + static_cast<unsigned long long>(r.episodes)));
      ++r.episodes;
    } else {
      copy_obs(step.obs);
    }
    if (record_states) r.states.push_back(env.get_state());
    const auto done = Clock::now();
    const double cpu = thread_cpu_us() - cpu0;
    r.ticks.push_back({us(woke - deadline), us(acted - woke), us(done - deadline), cpu});
    ++k;
    // A tick that ended after the next deadline missed it; skip every deadline already past.
    const auto next = start + k * period;
    if (done > next) {
      ++r.misses;
      if (cpu * 1e-6 > 1.0 / o.rate) ++r.compute_misses;
      const long behind = static_cast<long>((done - start) / period);  // the last deadline at or before done
      r.skipped += std::max(0L, behind - k + 1);
      k = std::max(k, behind + 1);
    }
  }
  r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

void report(const char* name, const std::vector<Tick>& ticks, double Tick::*field) {
  std::vector<double> v;
  v.reserve(ticks.size());
  for (const auto& t : ticks) v.push_back(t.*field);
  std::printf("  %-18s p50 %8.1f  p90 %8.1f  p99 %8.1f  p99.9 %8.1f  max %8.1f us\n", name,
              percentile(v, 0.5), percentile(v, 0.9), percentile(v, 0.99), percentile(v, 0.999),
              percentile(v, 1.0));
}

int usage(const char* msg) {
  std::fprintf(stderr,
               "control_loop: %s\nusage: control_loop [--seconds S] [--rate HZ] [--video OUT.mp4] "
               "[--seed N] [--check]\n",
               msg);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--check") {
      o.check = true;
    } else if (a == "--seconds" && has_value) {
      o.seconds = std::atof(argv[++i]);
    } else if (a == "--rate" && has_value) {
      o.rate = std::atof(argv[++i]);
    } else if (a == "--video" && has_value) {
      o.video = argv[++i];
    } else if (a == "--seed" && has_value) {
      o.seed = std::strtoull(argv[++i], nullptr, 10);
    } else {
      return usage(("unknown or incomplete option '" + a + "'").c_str());
    }
  }
  if (!(o.seconds > 0.0 && o.seconds <= 3600.0)) return usage("--seconds must be in (0, 3600]");
  if (o.rate == 0.0) o.rate = 1.0 / policy::kControlPeriod;
  if (!(o.rate > 0.0 && o.rate <= 20000.0)) return usage("--rate must be in (0, 20000] Hz");
  try {
    // The header writes actions in the env's own units (kRescale): the plant takes them as they are, without
    // the [-1, 1] rescaling the agent trained with.
    finerl::EnvOptions eo;
    eo.time_divisor = policy::kTimeDivisor;
    eo.rescale_actions = !policy::kRescale;
    auto env = finerl::make_env(policy::kEnvName, eo);
    if (env->spec().observation.dim() != static_cast<size_t>(policy::kObsDim) ||
        env->spec().action.dim() != static_cast<size_t>(policy::kActDim)) {
      std::fprintf(stderr, "control_loop: the policy's sizes (%d -> %d) do not match %s\n", policy::kObsDim,
                   policy::kActDim, policy::kEnvName);
      return 1;
    }
    if (!o.video.empty() && !finerl::ffmpeg_available()) {
      std::fprintf(stderr, "control_loop: --video needs ffmpeg on PATH\n");
      return 1;
    }

    LoopResult r;
    std::thread worker([&] { control_loop(*env, o, r, !o.video.empty()); });
    worker.join();

    const double ticks = static_cast<double>(r.ticks.size());
    std::printf(
        "%s policy on %s (d = %d): %zu ticks at %.1f Hz in %.2f s wall, %.2f s simulated, %ld episodes\n",
        policy::kAlgo, policy::kEnvName, policy::kTimeDivisor, r.ticks.size(), o.rate, r.wall_s, r.sim_time,
        r.episodes);
    report("wake-up lateness", r.ticks, &Tick::wake_late_us);
    report("policy forward", r.ticks, &Tick::policy_us);
    report("tick latency", r.ticks, &Tick::tick_us);
    report("tick work CPU", r.ticks, &Tick::work_cpu_us);
    std::printf(
        "deadline misses: %ld of %zu ticks (%.2f %%), %ld of them compute misses; %ld deadlines "
        "skipped\n",
        r.misses, r.ticks.size(), ticks > 0 ? 100.0 * static_cast<double>(r.misses) / ticks : 0.0,
        r.compute_misses, r.skipped);

    if (!o.video.empty()) {
      const double fps = std::min(30.0, o.rate);
      const int stride = std::max(1, static_cast<int>(std::lround(o.rate / fps)));
      finerl::VideoWriter video(o.video, o.rate / stride);
      finerl::Frame frame;
      for (size_t k = 0; k < r.states.size(); k += static_cast<size_t>(stride)) {
        env->set_state(r.states[k]);
        if (!env->render(480, 360, frame)) {
          std::fprintf(stderr, "control_loop: %s cannot render\n", policy::kEnvName);
          return 1;
        }
        video.write(frame);
      }
      video.close();
      std::printf("wrote %s (%d frames at %.1f fps: real time)\n", o.video.c_str(), video.frames(),
                  o.rate / stride);
    }
    if (o.check) {
      const char* strict = std::getenv("FINERL_RT_STRICT");
      const bool strict_on = strict != nullptr && std::strcmp(strict, "1") == 0;
      const long expected = std::llround(o.seconds * o.rate);
      if (static_cast<long>(r.ticks.size()) + r.skipped != expected) {
        std::fprintf(stderr, "check failed: %zu ticks + %ld skipped, expected %ld\n", r.ticks.size(),
                     r.skipped, expected);
        return 1;
      }
      if (r.compute_misses > 0) {
        std::fprintf(stderr, "check failed: %ld ticks took more CPU time than the period\n",
                     r.compute_misses);
        return 1;
      }
      if (strict_on ? r.misses > 0 : static_cast<double>(r.misses) > 0.05 * ticks) {
        std::fprintf(stderr, "check failed: %ld deadline misses (%s)\n", r.misses,
                     strict_on ? "FINERL_RT_STRICT=1 allows none" : "more than 5 % of the ticks");
        return 1;
      }
      std::printf("check passed\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "control_loop: %s\n", e.what());
    return 1;
  }
  return 0;
}
