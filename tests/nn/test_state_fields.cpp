// nn::StateFields: one list drives save and load, for every kind of field; old key names; misuse is reported.
#include <gtest/gtest.h>

#include <stdexcept>

#include "finerl/core/error.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/mlp.hpp"
#include "finerl/nn/optim.hpp"
#include "finerl/nn/state_fields.hpp"

using namespace finerl;

namespace {
struct Counter {  // an object with save/load under a prefix, as the replay buffer and noise processes
  int64_t n = 0;
  void save(Archive& ar, const std::string& p) const { ar.put(p + "/n", n); }
  void load(const Archive& ar, const std::string& p) { n = ar.get<int64_t>(p + "/n"); }
};

struct Agentish {
  at::Generator gen;
  nn::Mlp net;
  torch::Tensor t;
  std::unique_ptr<torch::optim::Adam> opt;
  Rng rng;
  Counter counter;
  double value = 0.0;
  bool flag = false;
  std::vector<float> fixed, any;
  nn::StateFields fields;

  explicit Agentish(uint64_t seed)
      : gen(nn::make_generator(seed)), net(nn::MlpSpec{.in = 3, .hidden = {4}, .out = 2}, gen), rng(seed) {
    t = torch::randn({2}, gen);
    opt = nn::make_adam(net->parameters(), {});
    fixed.assign(3, static_cast<float>(seed));
    fields.module("net", *net)
        .tensor("t", t)
        .optimizer("opt", *opt)
        .rng("rng", rng)
        .generator("gen", gen)
        .object("counter", counter)
        .value("value", value)
        .flag("flag", flag)
        .vector("fixed", fixed)
        .vector("any", any, nn::StateFields::Size::Any)
        .renamed_from("old_any");
  }
  void step() {  // changes every field
    auto loss = net->forward(torch::ones({1, 3})).sum();
    opt->zero_grad();
    loss.backward();
    opt->step();
    t.add_(1.0);
    rng.normal();
    torch::rand({1}, gen);
    ++counter.n;
    value += 0.5;
    flag = !flag;
    fixed[1] += 1.0f;
    any.push_back(static_cast<float>(counter.n));
  }
};

// Blob by blob (the failure names the key instead of printing the archive).
void expect_same_blobs(const Archive& got, const Archive& want) {
  ASSERT_EQ(got.keys(), want.keys());
  for (const auto& k : want.keys()) {
    if (k == "opt") continue;  // LibTorch writes optimiser state keyed by parameter addresses (checked below)
    if (k == "rng") {          // RngState has padding bytes
      const auto x = got.get<RngState>(k), y = want.get<RngState>(k);
      EXPECT_TRUE(x.s == y.s && x.spare_normal == y.spare_normal && x.has_spare == y.has_spare);
      continue;
    }
    EXPECT_TRUE(got.get_bytes(k) == want.get_bytes(k)) << k;
  }
}
}  // namespace

TEST(StateFields, LoadRestoresEveryKindAndResavesTheSameBytes) {
  Agentish a(1);
  a.step();
  a.step();
  Archive ar;
  a.fields.save(ar);
  EXPECT_EQ(ar.keys().size(), a.fields.keys().size() + 0u);  // one blob per field (the object writes one)
  Agentish b(2);
  b.fields.load(ar);
  Archive again;
  b.fields.save(again);
  expect_same_blobs(again, ar);
  EXPECT_EQ(b.counter.n, 2);
  EXPECT_EQ(b.value, 1.0);
  EXPECT_FALSE(b.flag);
  EXPECT_EQ(b.fixed, a.fixed);
  EXPECT_EQ(b.any, a.any);
  EXPECT_TRUE(torch::equal(b.t, a.t));
  EXPECT_EQ(b.rng.normal(), a.rng.normal());
  EXPECT_TRUE(torch::equal(torch::rand({3}, b.gen), torch::rand({3}, a.gen)));
  // The optimiser moments came along: the next step gives the same weights.
  a.step();
  b.step();
  for (size_t i = 0; i < a.net->parameters().size(); ++i)
    EXPECT_TRUE(torch::equal(a.net->parameters()[i], b.net->parameters()[i]));
}

TEST(StateFields, EveryFieldIsRequiredOnLoad) {
  Agentish a(1);
  a.step();
  Archive full;
  a.fields.save(full);
  for (const auto& missing : full.keys()) {
    Archive ar;
    for (const auto& k : full.keys())
      if (k != missing) ar.put_bytes(k, full.get_bytes(k));
    Agentish b(2);
    EXPECT_THROW(b.fields.load(ar), CheckpointError) << missing;
  }
}

TEST(StateFields, OldKeyIsReadWhenTheNewOneIsMissing) {
  Agentish a(1);
  a.step();
  a.step();
  Archive now;
  a.fields.save(now);
  Archive old;
  for (const auto& k : now.keys()) old.put_bytes(k == "any" ? "old_any" : k, now.get_bytes(k));
  Agentish b(2);
  b.fields.load(old);
  EXPECT_EQ(b.any, a.any);
  old.put_vector<float>("any", {7.0f});  // both present: the new key wins
  Agentish c(3);
  c.fields.load(old);
  EXPECT_EQ(c.any, std::vector<float>{7.0f});
}

TEST(StateFields, MisuseIsReported) {
  Agentish a(1);
  int64_t x = 0;
  EXPECT_THROW(a.fields.value("value", x), std::logic_error);  // listed twice
  nn::StateFields empty;
  EXPECT_THROW(empty.renamed_from("old"), std::logic_error);
  Archive ar;
  a.fields.save(ar);
  ar.put_vector<float>("fixed", {1.0f});  // a fixed-size vector of another size
  Agentish b(2);
  EXPECT_THROW(b.fields.load(ar), CheckpointError);
  Archive ar2;
  a.fields.save(ar2);
  nn::save_tensor(ar2, "t", torch::zeros({5}));  // a tensor of another shape
  EXPECT_THROW(b.fields.load(ar2), CheckpointError);
}
