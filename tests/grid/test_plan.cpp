// Plan expansion: cell counts, stable names, budgets x d, --scale, overrides, variants, errors, shipped
// plans.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "finerl/core/error.hpp"
#include "finerl/train/plan.hpp"

namespace finerl {
namespace {

std::string source_dir() {
  const char* s = std::getenv("FINERL_SOURCE_DIR");
  return s ? s : FINERL_TEST_SOURCE_DIR;
}

std::map<std::string, std::string> sets_of(const PlanCell& c) {
  std::map<std::string, std::string> m;
  for (const auto& [k, v] : c.sets) m[k] = v;  // later entries win, as with repeated --set
  return m;
}

const char* kPlan = R"(
name: t
algos: [acer, susacer]
envs: [Hopper, Ant]
time_divisors: [1, 3]
seeds: [0, 7]
budget: {steps: 3e6, eval_every: 30000, eval_episodes: 5, learning_starts: 1e4}
preset: "{algo}/tnnls"
set: {train.checkpoint_every: 100000}
overrides:
  - when: {algo: susacer, env: Ant}
    set: {susacer.e0: 4}
  - when: {d: 3}
    set: {acer.b: 3}
)";

TEST(Plan, ExpandsCartesianProductSeedMajor) {
  const Plan p = parse_plan(kPlan, "t.yaml");
  ASSERT_EQ(p.cells.size(), 2u * 2 * 2 * 2);
  EXPECT_EQ(p.cells[0].name, "Hopper-d1-acer-s0");
  EXPECT_EQ(p.cells[1].name, "Hopper-d1-susacer-s0");
  EXPECT_EQ(p.cells[2].name, "Hopper-d3-acer-s0");
  EXPECT_EQ(p.cells[8].name, "Hopper-d1-acer-s7");  // seed outermost
  std::set<std::string> names;
  for (size_t i = 0; i < p.cells.size(); ++i) {
    EXPECT_EQ(p.cells[i].index, static_cast<int>(i));
    names.insert(p.cells[i].name);
  }
  EXPECT_EQ(names.size(), p.cells.size());
  const PlanCell& c = p.cells[2];  // Hopper d3 acer
  EXPECT_EQ(c.steps, 9'000'000);
  EXPECT_EQ(c.eval_every, 90'000);
  EXPECT_EQ(c.eval_episodes, 5);
  EXPECT_EQ(c.preset, "acer/tnnls");
  auto s = sets_of(c);
  EXPECT_EQ(s["acer.learning_starts"], "10000");  // a base value: the agent multiplies by d
  EXPECT_FALSE(s.count("train.learning_starts"));
  EXPECT_EQ(s["acer.b"], "3");
  EXPECT_EQ(s["train.checkpoint_every"], "100000");
  EXPECT_FALSE(s.count("susacer.e0"));
  // susacer on Ant at d = 1 gets its override, not the d = 3 one.
  const PlanCell& ant = p.cells[5];
  EXPECT_EQ(ant.name, "Ant-d1-susacer-s0");
  EXPECT_EQ(sets_of(ant)["susacer.e0"], "4");
  EXPECT_FALSE(sets_of(ant).count("acer.b"));
}

TEST(Plan, TrainArgsAndListing) {
  const Plan p = parse_plan(kPlan, "t.yaml");
  const auto a = train_args(p.cells[2], "runs/t/Hopper-d3-acer-s0", 1);
  const std::vector<std::string> head{"--algo",         "acer",
                                      "--env",          "Hopper",
                                      "--time-divisor", "3",
                                      "--seed",         "0",
                                      "--steps",        "9000000",
                                      "--out",          "runs/t/Hopper-d3-acer-s0",
                                      "--threads",      "1",
                                      "--preset",       "acer/tnnls",
                                      "--set",          "train.eval_every=90000",
                                      "--set",          "train.eval_episodes=5"};
  ASSERT_GE(a.size(), head.size());
  EXPECT_EQ(std::vector<std::string>(a.begin(), a.begin() + static_cast<long>(head.size())), head);
  EXPECT_EQ(shell_quote("plain/path-1.yaml"), "plain/path-1.yaml");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("[256, 256]"), "'[256, 256]'");
}

TEST(Plan, ScaleShrinksEveryBudget) {
  const Plan p = parse_plan(R"(
name: s
algos: [susacer]
envs: [Hopper]
time_divisors: [1, 10]
seeds: 1
budget: {steps: 3e6, eval_every: 30000, learning_starts: 1e4}
sweep: {susacer.e0: [2, 8], susacer.t_e: [3e4, 1e5]}
scale_keys: [susacer.t_e]
)",
                            "s.yaml", 0.1);
  ASSERT_EQ(p.cells.size(), 2u * 4);
  const PlanCell& c = p.cells[1];
  EXPECT_EQ(c.name, "Hopper-d1-susacer-e0_2-t_e_1e5-s0");
  EXPECT_EQ(c.steps, 300'000);
  EXPECT_EQ(c.eval_every, 3'000);
  auto s = sets_of(c);
  EXPECT_EQ(s["susacer.learning_starts"], "1000");
  EXPECT_EQ(s["susacer.t_e"], "10000");
  EXPECT_EQ(s["susacer.e0"], "2");  // not a scale key
  EXPECT_EQ(p.cells[4].name, "Hopper-d10-susacer-e0_2-t_e_3e4-s0");
  EXPECT_EQ(p.cells[4].steps, 3'000'000);
  EXPECT_EQ(p.cells[4].eval_every, 30'000);
  // Tiny scales never reach zero.
  const Plan tiny =
      parse_plan("{algos: [a], envs: [E], seeds: 1, budget: {steps: 10, eval_every: 5}}", "x", 1e-6);
  EXPECT_EQ(tiny.cells[0].steps, 1);
  EXPECT_EQ(tiny.cells[0].eval_every, 1);
  // Per-algo learning start: named algos get value x scale (base steps; x d by the agent), others keep their
  // default (no --set).
  const Plan ls = parse_plan(
      "{algos: [acer, ppo], envs: [E], time_divisors: [3], seeds: 1, budget: {steps: 1e6, eval_every: 1e4, "
      "learning_starts: {acer: 1e3}}}",
      "ls", 0.5);
  EXPECT_EQ(sets_of(ls.cells[0])["acer.learning_starts"], "500");
  EXPECT_TRUE(ls.cells[1].sets.empty());
}

TEST(Plan, VariantsRestrictedToAlgos) {
  const Plan p = parse_plan(R"(
algos: [susacer, sac]
envs: [Ant]
seeds: 2
budget: {steps: 1000, eval_every: 100}
variants:
  - {name: fast, set: {susacer.e0: 2}}
  - {name: slow, set: {susacer.e0: 8}}
variant_algos: [susacer]
)",
                            "v.yaml");
  ASSERT_EQ(p.cells.size(), 2u * (2 + 1));
  EXPECT_EQ(p.cells[0].name, "Ant-d1-susacer-fast-s0");
  EXPECT_EQ(p.cells[1].name, "Ant-d1-susacer-slow-s0");
  EXPECT_EQ(p.cells[2].name, "Ant-d1-sac-s0");
  EXPECT_TRUE(p.cells[2].sets.empty());
  EXPECT_EQ(p.name, "grid");
}

TEST(Plan, BadPlansNameTheField) {
  auto msg = [](const std::string& text) {
    try {
      parse_plan(text, "bad.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg("algos: [a]\nenvs: [b]\nseeds: 1\n").find("budget"), std::string::npos);
  EXPECT_NE(
      msg("{algos: [a], envs: [b], seeds: 1, budget: {steps: -5, eval_every: 1}}").find("budget.steps = -5"),
      std::string::npos);
  EXPECT_NE(
      msg("{algos: [a], envs: [b], seeds: 1, budget: {steps: 5, eval_every: 1}, sede: 3}").find("'sede'"),
      std::string::npos);
  EXPECT_NE(
      msg("{algos: [a], envs: [b], seeds: 1, budget: {steps: 5, eval_every: 1, evl: 2}}").find("budget.evl"),
      std::string::npos);
  EXPECT_NE(msg("algos: [a\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(msg("{algos: [a], envs: [b], seeds: 1, budget: {steps: 5, eval_every: 1}, "
                "overrides: [{when: {sigma: 1}, set: {a.b: 1}}]}")
                .find("when.sigma"),
            std::string::npos);
  EXPECT_NE(msg("{algos: [a], envs: [b], seeds: 1, budget: {steps: 5, eval_every: 1}, "
                "variants: [{name: x}, {name: x}]}")
                .find("both named"),
            std::string::npos);
  EXPECT_THROW(load_plan("/nonexistent/plan.yaml"), UsageError);
  EXPECT_THROW(parse_plan(kPlan, "t.yaml", 0.0), ConfigError);
}

// Inputs the `plan` fuzz target found (docs/testing.md, "Fuzzing"; tests/fuzz/corpus/plan/regress-*.yaml): each
// was a crash, an undefined integer conversion, a wrapped-around divisor or a plan that never finished parsing.
TEST(Plan, HugeOrMalformedValuesAreErrorsNotCrashes) {
  auto msg = [](const std::string& text, double scale = 1.0) {
    try {
      parse_plan(text, "bad.yaml", scale);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base = "algos: [sac]\nenvs: [Pendulum]\nbudget: {steps: 1e4, eval_every: 1e3}\n";
  EXPECT_NE(msg(base + "seeds: 1\nvariants: [1]\n").find("variants[] entry needs a name"), std::string::npos);
  EXPECT_NE(msg(base + "seeds: 9e15\n").find("seeds (a count) = 9e15 must be a positive integer"),
            std::string::npos);
  EXPECT_NE(msg(base + "seeds: 1\ntime_divisors: [4294967297]\n").find("of at most 1000000"),
            std::string::npos);
  EXPECT_NE(
      msg("algos: [a]\nenvs: [b]\nseeds: 1\nbudget: {steps: 9e15, eval_every: 1}\ntime_divisors: [2000]\n")
          .find("budget.steps x d"),
      std::string::npos);
  // An integral value too large for an integer budget scales as a real number (it was an undefined cast).
  const Plan p = parse_plan(base + "seeds: 1\nscale_keys: [a.b]\nset: {a.b: 1e300}\n", "big.yaml", 0.5);
  EXPECT_EQ(sets_of(p.cells.at(0)).at("a.b"), "5e+299");
  std::string sweep = base + "seeds: 1\nsweep: {";
  for (int i = 0; i < 20; ++i) {  // 4^20 variants
    sweep += i ? ", k" : "k";
    sweep += std::to_string(i);
    sweep += ": [1, 2, 3, 4]";
  }
  EXPECT_NE(msg(sweep + "}\n").find("sweep makes more than 10000 variants"), std::string::npos);
  EXPECT_NE(
      msg("algos: [a, b, c, d]\nenvs: [e, f, g, h, i]\nseeds: 1000\nbudget: {steps: 1, eval_every: 1}\n")
          .find("expands to 20000 cells"),
      std::string::npos);
}

TEST(Plan, ScaleOutsideItsRangeNamesTheRange) {
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    try {
      parse_plan(kPlan, "t.yaml", bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("must be a finite number > 0"), std::string::npos) << m;
      EXPECT_LT(m.size(), 120u) << m;  // no 300-digit rendering of a double's range
    }
  }
}

// An overrides clause whose `when` names a value no cell has (a typo), or that no cell satisfies as a whole,
// would be a silent no-op: it is an error naming the clause. All bad clauses are reported at once.
TEST(Plan, OverrideClausesMustMatchCells) {
  auto msg = [](const std::string& overrides) {
    try {
      parse_plan(std::string(kPlan).substr(0, std::string(kPlan).find("overrides:")) + overrides, "o.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // The base plan: algos acer, susacer; envs Hopper, Ant; d 1, 3; no variants.
  EXPECT_EQ(msg("overrides: [{when: {algo: susacer, env: [Ant, Hopper], d: 3.0}, set: {a.b: 1}}]"),
            "no error");
  std::string m =
      msg("overrides: [{when: {algo: susacer, env: Ant}, set: {a.b: 1}},\n"
          "            {when: {algo: susacer, env: Hoper}, set: {a.b: 1}}]");
  EXPECT_NE(
      m.find("plan o.yaml: overrides[1] (when: {algo: susacer, env: Hoper}): env = Hoper matches no cell "
             "(the cells' env values: Hopper, Ant)"),
      std::string::npos)
      << m;
  EXPECT_EQ(m.find("overrides[0]"), std::string::npos) << m;
  m = msg("overrides: [{when: {d: [1, 2]}, set: {a.b: 1}}]");
  EXPECT_NE(m.find("overrides[0] (when: {d: [1, 2]}): d = 2 matches no cell (the cells' d values: 1, 3)"),
            std::string::npos)
      << m;
  m = msg("overrides: [{when: {variant: fast}, set: {a.b: 1}}]");
  EXPECT_NE(m.find("variant = fast matches no cell"), std::string::npos) << m;
  m = msg("overrides: [{when: {algo: sac}, set: {a.b: 1}}]");
  EXPECT_NE(m.find("algo = sac matches no cell (the cells' algo values: acer, susacer)"), std::string::npos)
      << m;
  m = msg("overrides: [{when: {sigma: 1}, set: {a.b: 1}}]");
  EXPECT_NE(m.find("overrides[0].when.sigma is not a cell axis (allowed: algo, env, d, variant)"),
            std::string::npos)
      << m;
  m = msg("overrides: [{when: {env: []}, set: {a.b: 1}}]");
  EXPECT_NE(m.find("overrides[0].when.env is an empty list"), std::string::npos) << m;
  // Two bad clauses: both listed.
  m = msg("overrides: [{when: {algo: acr}, set: {a.b: 1}}, {when: {env: ant}, set: {a.b: 1}}]");
  EXPECT_NE(m.find("2 overrides problems"), std::string::npos) << m;
  EXPECT_NE(m.find("overrides[0] (when: {algo: acr}): algo = acr"), std::string::npos) << m;
  EXPECT_NE(m.find("overrides[1] (when: {env: ant}): env = ant"), std::string::npos) << m;
  // Every value exists, but no cell has them together: variants apply to susacer only.
  const char* kVariants = R"(
algos: [susacer, sac]
envs: [Ant]
seeds: 1
budget: {steps: 1000, eval_every: 100}
variants: [{name: fast, set: {susacer.e0: 2}}]
variant_algos: [susacer]
overrides:
  - when: {algo: sac, variant: fast}
    set: {sac.tau: 0.1}
)";
  try {
    parse_plan(kVariants, "v.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("overrides[0] (when: {algo: sac, variant: fast}) matches no cell"),
              std::string::npos)
        << e.what();
  }
}

TEST(Plan, ShippedPlansHaveThePapersBudgets) {
  const std::string dir = source_dir() + "/plans/";
  const Plan tnnls = load_plan(dir + "tnnls.yaml");
  EXPECT_EQ(tnnls.cells.size(), 5u * 4 * 3 * 5);
  std::map<int, int64_t> steps_by_d;
  for (const auto& c : tnnls.cells) {
    steps_by_d[c.time_divisor] = c.steps;
    EXPECT_EQ(c.eval_every, 30000 * c.time_divisor) << c.name;
    EXPECT_EQ(c.eval_episodes, 5);
  }
  EXPECT_EQ(steps_by_d[1], 3'000'000);
  EXPECT_EQ(steps_by_d[3], 9'000'000);
  EXPECT_EQ(steps_by_d[10], 30'000'000);
  for (const auto& c : tnnls.cells) {
    if (c.algo == "acer" || c.algo == "acerac") {
      EXPECT_EQ(c.preset, c.algo + "/tnnls");
    } else {
      EXPECT_EQ(c.preset, "") << c.name;
    }
  }

  const Plan abl = load_plan(dir + "susacer_ablation.yaml");
  EXPECT_EQ(abl.cells.size(), 4u * 9 * 5);
  std::set<std::pair<std::string, std::string>> grid;
  for (const auto& c : abl.cells) {
    auto s = sets_of(c);
    grid.insert({s["susacer.e0"], s["susacer.t_e"]});
  }
  EXPECT_EQ(grid.size(), 9u);
  EXPECT_TRUE(grid.count({"8", "3e5"}));

  const Plan cmp = load_plan(dir + "susacer_comparison.yaml");
  EXPECT_EQ(cmp.cells.size(), 4u * 4 * 5);
  for (const auto& c : cmp.cells) {
    auto s = sets_of(c);
    if (c.algo == "susacer" && c.env == "Hopper") {
      EXPECT_EQ(s["susacer.e0"], "2");
      EXPECT_EQ(s["susacer.t_e"], "3e5");
    }
    if (c.algo != "susacer") {
      EXPECT_FALSE(s.count("susacer.e0")) << c.name;
    }
  }
  const Plan smoke = load_plan(dir + "smoke.yaml");
  EXPECT_EQ(smoke.cells.size(), 4u);
  for (const auto& c : smoke.cells) EXPECT_LE(c.steps, 5000);
}

}  // namespace
}  // namespace finerl

namespace finerl {
namespace {

TEST(Plan, StepsPerAlgoAndPresetPerEnv) {
  const Plan p = parse_plan(R"(
name: h
algos: [hac, hits]
envs: [Drawbridge, PendulumHAC]
seeds: 1
budget: {steps: {hac: 5e5, hits: 8e5}, eval_every: 1e5}
preset: "{algo}/{env}"
)",
                            "h.yaml");
  ASSERT_EQ(p.cells.size(), 4u);
  for (const auto& c : p.cells) {
    EXPECT_EQ(c.steps, c.algo == "hac" ? 500000 : 800000) << c.name;
    EXPECT_EQ(c.preset, c.algo + "/" + (c.env == "Drawbridge" ? "drawbridge" : "pendulumhac")) << c.name;
  }
  try {
    parse_plan(
        "name: h\nalgos: [hac, hits]\nenvs: [Drawbridge]\nseeds: 1\nbudget: {steps: {hac: 5e5}, "
        "eval_every: 1e5}\n",
        "h.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("budget.steps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hits"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace finerl
