// TimeLimit and RescaleAction: truncation with the true final observation, the step counter in the state,
// the affine action map (no clipping) and the shared action checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/classic/pendulum.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/env/wrappers.hpp"

namespace finerl {
namespace {

template <class E, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

// Records the action it receives; terminates when told to.
class RecordingEnv final : public Env {
 public:
  RecordingEnv(Box action, int terminate_at = -1) : terminate_at_(terminate_at) {
    spec_.id = "Recording";
    spec_.observation = Box::uniform(1, -1e9f, 1e9f);
    spec_.action = std::move(action);
    spec_.max_episode_steps = 0;
  }
  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t) override {
    t_ = 0;
    obs_[0] = 0;
    return obs_;
  }
  StepResult step(std::span<const float> a) override {
    check_action(spec_, a);
    last.assign(a.begin(), a.end());
    obs_[0] = static_cast<float>(++t_);
    StepResult r;
    r.obs = obs_;
    r.reward = 1.0;
    r.terminated = t_ == terminate_at_;
    return r;
  }
  std::vector<double> get_state() const override { return {static_cast<double>(t_)}; }
  void set_state(std::span<const double> s) override { t_ = static_cast<int>(s[0]); }
  std::vector<float> last;

 private:
  EnvSpec spec_;
  int t_ = 0, terminate_at_;
  float obs_[1] = {0};
};

TEST(RescaleAction, AffineMapWithoutClipping) {
  auto inner = std::make_unique<RecordingEnv>(Box({-2.0f, 0.0f}, {6.0f, 1.0f}));
  RecordingEnv* rec = inner.get();
  RescaleAction env(std::move(inner));
  EXPECT_EQ(env.spec().action.low, (std::vector<float>{-1.0f, -1.0f}));
  EXPECT_EQ(env.spec().action.high, (std::vector<float>{1.0f, 1.0f}));
  env.reset(0);
  const auto map = [&](float a, float b) {
    const float act[2] = {a, b};
    env.step(act);
    return rec->last;
  };
  EXPECT_EQ(map(-1, -1), (std::vector<float>{-2.0f, 0.0f}));
  EXPECT_EQ(map(1, 1), (std::vector<float>{6.0f, 1.0f}));
  EXPECT_EQ(map(0, 0), (std::vector<float>{2.0f, 0.5f}));
  EXPECT_EQ(map(0.25f, -0.5f), (std::vector<float>{3.0f, 0.25f}));
  EXPECT_EQ(map(1.5f, -3.0f), (std::vector<float>{8.0f, -1.0f}));  // beyond the box: mapped, not clipped
  std::vector<float> out(2);
  const float a[2] = {0.5f, 0.5f};
  env.to_env(a, out);
  EXPECT_EQ(out, (std::vector<float>{4.0f, 0.75f}));
}

TEST(RescaleAction, RejectsUnboundedBoxAndBadActions) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(error_of<UsageError>([&] { RescaleAction(std::make_unique<RecordingEnv>(Box({-inf}, {inf}))); }),
            "Recording: cannot rescale actions to the unbounded action box Box(1, [-inf, inf])");
  RescaleAction env(std::make_unique<RecordingEnv>(Box::uniform(2, -2, 2)));
  env.reset(0);
  const float bad[2] = {0.0f, -inf};
  EXPECT_EQ(error_of<EnvError>([&] { env.step(bad); }), "Recording: action[1] = -inf is not finite");
  const float one[1] = {0.0f};
  EXPECT_EQ(error_of<EnvError>([&] { env.step(one); }), "Recording: action has 1 elements, expected 2");
}

TEST(TimeLimit, TruncatesAtTheLimitWithTheTrueFinalObservation) {
  // Wrapped Pendulum vs a bare copy stepped with the same (mapped) actions.
  auto env = make_env("Pendulum");
  Pendulum bare;
  EXPECT_EQ(env->spec().max_episode_steps, 200);
  env->reset(5);
  bare.reset(5);
  Rng rng(1);
  for (int t = 1; t <= 200; ++t) {
    const float a[1] = {static_cast<float>(rng.uniform(-1, 1))};
    const float a_env[1] = {2.0f * a[0]};
    const StepResult r = env->step(a);
    const StepResult rb = bare.step(a_env);
    ASSERT_EQ(std::vector<float>(r.obs.begin(), r.obs.end()),
              std::vector<float>(rb.obs.begin(), rb.obs.end()));
    ASSERT_EQ(r.reward, rb.reward);
    ASSERT_FALSE(r.terminated);
    ASSERT_EQ(r.truncated, t == 200) << t;
  }
  const float a[1] = {0.0f};
  EXPECT_EQ(error_of<EnvError>([&] { env->step(a); }),
            "Pendulum: step() after the episode ended (terminated or truncated); call reset() first");
  env->reset(6);
  EXPECT_FALSE(env->step(a).truncated);
}

TEST(TimeLimit, TerminationEndsTheEpisodeAndOverrideLimits) {
  TimeLimit env(std::make_unique<RecordingEnv>(Box::uniform(1, -1, 1), 3), 10);
  const float a[1] = {0.0f};
  EXPECT_EQ(error_of<EnvError>([&] { env.step(a); }), "Recording: step() before reset()");
  env.reset(0);
  env.step(a);
  env.step(a);
  const StepResult r = env.step(a);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_THROW(env.step(a), EnvError);

  auto short_env = make_env("Pendulum", {.max_episode_steps = 5});
  EXPECT_EQ(short_env->spec().max_episode_steps, 5);
  short_env->reset(0);
  for (int t = 1; t <= 5; ++t) EXPECT_EQ(short_env->step(a).truncated, t == 5);

  auto unlimited = make_env("Pendulum", {.max_episode_steps = 0});
  EXPECT_EQ(unlimited->spec().max_episode_steps, 0);
  unlimited->reset(0);
  for (int t = 0; t < 1000; ++t) ASSERT_FALSE(unlimited->step(a).truncated);
}

TEST(TimeLimit, StateRoundTripIsExactMidEpisodeAndKeepsTheCounter) {
  auto a = make_env("Pendulum");
  auto b = make_env("Pendulum");
  a->reset(11);
  b->reset(99);  // different episode: set_state must overwrite everything
  Rng rng(3);
  const auto action = [&] { return static_cast<float>(rng.uniform(-1.2, 1.2)); };
  for (int t = 0; t < 57; ++t) {
    const float u[1] = {action()};
    a->step(u);
  }
  const std::vector<double> snap = a->get_state();
  ASSERT_EQ(snap.size(), 4u);  // theta, theta_dot, elapsed steps, episode-over flag
  EXPECT_EQ(snap[2], 57.0);
  b->set_state(snap);
  EXPECT_EQ(b->get_state(), snap);
  int ended_at = -1;
  for (int t = 58; t <= 200; ++t) {
    const float u[1] = {action()};
    const StepResult ra = a->step(u);
    const std::vector<float> oa(ra.obs.begin(), ra.obs.end());
    const double rwa = ra.reward;
    const StepResult rb = b->step(u);
    ASSERT_EQ(oa, std::vector<float>(rb.obs.begin(), rb.obs.end())) << t;  // bit for bit
    ASSERT_EQ(rwa, rb.reward) << t;
    ASSERT_EQ(ra.truncated, rb.truncated) << t;
    ASSERT_EQ(a->get_state(), b->get_state()) << t;
    if (rb.truncated) ended_at = t;
  }
  EXPECT_EQ(ended_at, 200);  // the restored copy truncates at the original episode's step 200
  // Restoring a finished episode keeps it finished.
  auto c = make_env("Pendulum");
  c->set_state(a->get_state());
  const float z[1] = {0.0f};
  EXPECT_THROW(c->step(z), EnvError);
  // Counters that do not fit the limit are rejected.
  std::vector<double> bad = snap;
  bad[2] = 201;
  EXPECT_EQ(error_of<EnvError>([&] { c->set_state(bad); }),
            "Pendulum: set_state has an invalid time-limit counter (201 steps of 200)");
  bad[2] = 2.5;
  EXPECT_THROW(c->set_state(bad), EnvError);
}

}  // namespace
}  // namespace finerl
