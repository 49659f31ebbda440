#include "finerl/algo/random_agent.hpp"

#include "finerl/algo/registry.hpp"

namespace finerl {

RandomAgentConfig RandomAgentConfig::from(const Config& c) {
  RandomAgentConfig r;
  r.learning_starts = c.get_int("random.learning_starts", r.learning_starts, Range::non_negative());
  r.update_every = c.get_int("random.update_every", r.update_every, Range::at_least(1));
  return r;
}

RandomAgent::RandomAgent(const EnvSpec& spec, const RandomAgentConfig& cfg, uint64_t seed)
    : act_dim_(spec.action.dim()), cfg_(cfg) {
  state_.explore = Rng::derive(seed, "random/explore");
}

void RandomAgent::act(std::span<const float>, bool explore, std::span<float> action) {
  // Deterministic "policy" = the centre of the box, so evaluation never consumes the exploration stream.
  for (size_t i = 0; i < act_dim_; ++i)
    action[i] = explore ? static_cast<float>(state_.explore.uniform(-1.0, 1.0)) : 0.0f;
}

void RandomAgent::observe(const Transition& t) {
  ++state_.observed;
  state_.reward_sum += t.reward;
}

UpdateStats RandomAgent::update() {
  ++state_.updates;
  UpdateStats s;
  s.add("mean_reward", state_.observed ? state_.reward_sum / static_cast<double>(state_.observed) : 0.0);
  return s;
}

void RandomAgent::save(Archive& ar) const {
  ar.put_rng("agent/rng/explore", state_.explore);
  ar.put("agent/observed", state_.observed);
  ar.put("agent/updates", state_.updates);
  ar.put("agent/episodes", state_.episodes);
  ar.put("agent/reward_sum", state_.reward_sum);
}

void RandomAgent::load(const Archive& ar) {
  ar.get_rng("agent/rng/explore", state_.explore);
  state_.observed = ar.get<int64_t>("agent/observed");
  state_.updates = ar.get<int64_t>("agent/updates");
  state_.episodes = ar.get<int64_t>("agent/episodes");
  state_.reward_sum = ar.get<double>("agent/reward_sum");
}

void RandomAgent::save_policy(Archive& ar) const {
  ar.put<uint64_t>("policy/act_dim", act_dim_);
}
void RandomAgent::load_policy(const Archive& ar) {
  if (ar.get<uint64_t>("policy/act_dim") != act_dim_)
    throw CheckpointError("random policy: action size mismatch");
}

std::vector<AgentFactoryEntry> reference_agents() {
  return {{"random", "uniform-random actions in [-1, 1] (reference agent, no learning)",
           [](const AgentContext& ctx) -> std::unique_ptr<Agent> {
             return std::make_unique<RandomAgent>(ctx.spec, RandomAgentConfig::from(ctx.config), ctx.seed);
           }}};
}

}  // namespace finerl
