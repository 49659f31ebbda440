// Config tree: YAML parsing, overrides, every validation error (exact key, value and range in the message),
// unknown-key detection with suggestions, and the to_yaml() round trip.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "finerl/core/config.hpp"

namespace finerl {
namespace {

// The exact message of the ConfigError thrown by `f`; fails the test if nothing (or another type) is thrown.
template <class F>
std::string config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

TEST(Range, ContainsAndDescribe) {
  EXPECT_TRUE(Range::half_open(0, 1).contains(0.0));
  EXPECT_FALSE(Range::half_open(0, 1).contains(1.0));
  EXPECT_TRUE(Range::closed(0, 1).contains(1.0));
  EXPECT_FALSE(Range::open(0, 1).contains(0.0));
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_TRUE(Range::non_negative().contains(0.0));
  EXPECT_FALSE(Range::at_least(1).contains(0.999));
  EXPECT_FALSE(Range::any().contains(std::nan("")));
  EXPECT_TRUE(Range::any().contains(-1e300));

  EXPECT_EQ(Range::half_open(0, 1).describe(), "[0, 1)");
  EXPECT_EQ(Range::closed(-1, 0.5).describe(), "[-1, 0.5]");
  EXPECT_EQ(Range::open(0, 1).describe(), "(0, 1)");
  EXPECT_EQ(Range::positive().describe(), "> 0");
  EXPECT_EQ(Range::non_negative().describe(), ">= 0");
  EXPECT_EQ(Range::at_least(1).describe(), ">= 1");
  EXPECT_EQ((Range{-std::numeric_limits<double>::infinity(), 2, false, true}).describe(), "< 2");
  EXPECT_EQ(Range::any().describe(), "any number");
  EXPECT_EQ(Range::positive().describe(), "> 0");
}

TEST(Config, ParsesNestedYamlIntoDottedKeys) {
  const auto c = Config::from_yaml_string(R"(
train:
  steps: 3e6
  seed: 7
  eval: {every: 30000, episodes: 5}
acerac:
  alpha: 0.5
  hidden: [256, 256]
  deterministic_eval: yes
env:
  name: "HalfCheetah"
)");
  EXPECT_EQ(c.keys(), (std::vector<std::string>{"acerac.alpha", "acerac.deterministic_eval", "acerac.hidden",
                                                "env.name", "train.eval.episodes", "train.eval.every",
                                                "train.seed", "train.steps"}));
  EXPECT_EQ(c.get_int("train.steps", 0), 3000000);
  EXPECT_EQ(c.get_int("train.seed", 0), 7);
  EXPECT_EQ(c.get_int("train.eval.every", 0), 30000);
  EXPECT_DOUBLE_EQ(c.get_double("acerac.alpha", 0), 0.5);
  EXPECT_EQ(c.get_int_list("acerac.hidden", {}), (std::vector<int64_t>{256, 256}));
  EXPECT_TRUE(c.get_bool("acerac.deterministic_eval", false));
  EXPECT_EQ(c.get_string("env.name", ""), "HalfCheetah");
  EXPECT_EQ(c.raw("acerac.hidden"), "[256, 256]");
  EXPECT_EQ(c.unused_keys(), std::vector<std::string>{"train.eval.episodes"});
}

TEST(Config, EmptyDocumentIsAnEmptyConfig) {
  EXPECT_TRUE(Config::from_yaml_string("").keys().empty());
  EXPECT_TRUE(Config::from_yaml_string("# only a comment\n").keys().empty());
}

TEST(Config, DefaultsAreRecordedAndMarkedUsed) {
  Config c;
  EXPECT_EQ(c.get_int("train.steps", 1000), 1000);
  EXPECT_DOUBLE_EQ(c.get_double("sac.lr", 3e-4), 3e-4);
  EXPECT_FALSE(c.get_bool("train.render", false));
  EXPECT_EQ(c.get_string("env.name", "Pendulum"), "Pendulum");
  EXPECT_EQ(c.get_int_list("nn.hidden", {64, 64}), (std::vector<int64_t>{64, 64}));
  EXPECT_EQ(c.get_double_list("x.w", {0.5, 1e-7}), (std::vector<double>{0.5, 1e-7}));
  EXPECT_EQ(c.get_string_list("x.names", {"a", "b"}), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(c.has("train.steps"));
  EXPECT_EQ(c.raw("train.steps"), "1000");
  EXPECT_EQ(c.raw("sac.lr"), "0.0003");
  EXPECT_EQ(c.raw("x.w"), "[0.5, 1e-07]");
  EXPECT_EQ(c.raw("train.render"), "false");
  EXPECT_TRUE(c.unused_keys().empty());
  EXPECT_NO_THROW(c.check_all_used());
  // A later read sees the recorded default, not a different default.
  EXPECT_EQ(c.get_int("train.steps", 5), 1000);
}

TEST(Config, SetAssignmentParsesScalarsListsQuotesAndSplitsAtTheFirstEquals) {
  auto c = Config::from_yaml_string("acerac: {alpha: 0.5, n: 2}\n");
  c.set_assignment("acerac.alpha=0.8");
  c.set_assignment(" acerac.n = 4 ");
  c.set_assignment("nn.hidden=[256,256]");
  c.set_assignment("nn.sizes=[ ]");
  c.set_assignment("env.name='Hopper'");
  c.set_assignment("train.note=a=b");  // only the first '=' separates the key
  c.set_assignment("train.tag=");
  c.set_assignment("train.url=http://x:1/y");
  EXPECT_DOUBLE_EQ(c.get_double("acerac.alpha", 0), 0.8);
  EXPECT_EQ(c.get_int("acerac.n", 0), 4);
  EXPECT_EQ(c.get_int_list("nn.hidden", {}), (std::vector<int64_t>{256, 256}));
  EXPECT_TRUE(c.get_int_list("nn.sizes", {1}).empty());
  EXPECT_EQ(c.get_string("env.name", ""), "Hopper");
  EXPECT_EQ(c.get_string("train.note", ""), "a=b");
  EXPECT_EQ(c.get_string("train.tag", "x"), "");
  EXPECT_EQ(c.get_string("train.url", ""), "http://x:1/y");
  // A single value reads as a one-element list.
  c.set_assignment("nn.one=64");
  EXPECT_EQ(c.get_int_list("nn.one", {}), std::vector<int64_t>{64});
  // An override replaces a list by a scalar and back.
  c.set_assignment("nn.hidden=32");
  EXPECT_EQ(c.raw("nn.hidden"), "32");
  c.erase("nn.hidden");
  EXPECT_FALSE(c.has("nn.hidden"));
}

TEST(Config, OverrideErrors) {
  Config c;
  EXPECT_EQ(config_error([&] { c.set_assignment("acerac.alpha"); }),
            "--set acerac.alpha: expected KEY=VALUE, e.g. --set acerac.alpha=0.5");
  EXPECT_NE(config_error([&] { c.set_assignment("a.b=[1, 2"); }).find("--set a.b=[1, 2: malformed value"),
            std::string::npos);
  EXPECT_NE(config_error([&] { c.set_assignment("a.b={x: 1}"); }).find("not a map"), std::string::npos);
  EXPECT_NE(
      config_error([&] { c.set_assignment("a.b=[[1], 2]"); }).find("list elements must be plain values"),
      std::string::npos);
  EXPECT_NE(config_error([&] { c.set_assignment("=3"); }).find("invalid config key ''"), std::string::npos);
  EXPECT_NE(config_error([&] { c.set_assignment("a..b=3"); }).find("invalid config key 'a..b'"),
            std::string::npos);
  EXPECT_NE(config_error([&] { c.set_assignment("a b=3"); }).find("invalid config key 'a b'"),
            std::string::npos);
}

TEST(Config, ValueAndSectionCannotClash) {
  Config c;
  c.set("train.eval", "5");
  EXPECT_EQ(
      config_error([&] { c.set("train.eval.every", "3"); }),
      "config key 'train.eval.every' clashes with the value 'train.eval' (a key cannot be both a value and "
      "a section)");
  Config d;
  d.set("train.eval.every", "3");
  EXPECT_EQ(config_error([&] { d.set("train.eval", "5"); }),
            "config key 'train.eval' clashes with the section key 'train.eval.every' (a key cannot be both a "
            "value and a section)");
  d.set("train.evaluation", "1");  // a longer name with the same prefix is no clash
  EXPECT_TRUE(d.has("train.evaluation"));
}

TEST(Config, MergeDefaultsKeepsExistingValues) {
  auto user = Config::from_yaml_string("acerac: {alpha: 0.9}\n");
  const auto preset = Config::from_yaml_string("acerac: {alpha: 0.5, n: 3}\n");
  user.merge_defaults(preset);
  EXPECT_DOUBLE_EQ(user.get_double("acerac.alpha", 0), 0.9);
  EXPECT_EQ(user.get_int("acerac.n", 0), 3);
}

TEST(Config, DoubleErrors) {
  Config c;
  c.set("acerac.alpha", "1.5");
  EXPECT_EQ(config_error([&] { c.get_double("acerac.alpha", 0.5, Range::half_open(0, 1)); }),
            "acerac.alpha = 1.5 is out of range: must be in [0, 1)");
  c.set("acerac.alpha", "1");
  EXPECT_EQ(config_error([&] { c.get_double("acerac.alpha", 0.5, Range::half_open(0, 1)); }),
            "acerac.alpha = 1 is out of range: must be in [0, 1)");
  c.set("sac.lr", "0");
  EXPECT_EQ(config_error([&] { c.get_double("sac.lr", 3e-4, Range::positive()); }),
            "sac.lr = 0 is out of range: must be > 0");
  c.set("sac.lr", "fast");
  EXPECT_EQ(config_error([&] { c.get_double("sac.lr", 3e-4); }), "sac.lr = fast is not a number");
  c.set("sac.lr", "1e-3x");
  EXPECT_EQ(config_error([&] { c.get_double("sac.lr", 3e-4); }), "sac.lr = 1e-3x is not a number");
  c.set("sac.lr", "0x10");
  EXPECT_EQ(config_error([&] { c.get_double("sac.lr", 3e-4); }), "sac.lr = 0x10 is not a number");
  c.set("sac.lr", "nan");
  EXPECT_EQ(config_error([&] { c.get_double("sac.lr", 3e-4); }), "sac.lr = nan is not a finite number");
  c.set("sac.lr", ".inf");
  EXPECT_EQ(config_error([&] { c.get_double("sac.lr", 3e-4); }), "sac.lr = .inf is not a finite number");
  c.set_list("sac.lr", {"1", "2"});
  EXPECT_EQ(config_error([&] { c.get_double("sac.lr", 3e-4); }),
            "sac.lr = [1, 2] is not a number (got a list)");
  c.set("sac.lr", "  2.5e-4 ");
  EXPECT_DOUBLE_EQ(c.get_double("sac.lr", 0), 2.5e-4);
  c.set("sac.lr", "-.5");
  EXPECT_DOUBLE_EQ(c.get_double("sac.lr", 0), -0.5);
}

TEST(Config, IntParsingAndErrors) {
  Config c;
  const auto get = [&](const std::string& text, Range r = Range::any()) {
    c.set("train.steps", text);
    return c.get_int("train.steps", 0, r);
  };
  EXPECT_EQ(get("3e6"), 3000000);
  EXPECT_EQ(get("1E5"), 100000);
  EXPECT_EQ(get("2.0"), 2);
  EXPECT_EQ(get("+7"), 7);
  EXPECT_EQ(get("-12"), -12);
  EXPECT_EQ(get("9007199254740993"),
            9007199254740993LL);  // not representable as a double: parsed as an integer
  EXPECT_EQ(config_error([&] { get("-5", Range::at_least(1)); }),
            "train.steps = -5 is out of range: must be >= 1");
  EXPECT_EQ(config_error([&] { get("0", Range::at_least(1)); }),
            "train.steps = 0 is out of range: must be >= 1");
  EXPECT_EQ(config_error([&] { get("abc"); }), "train.steps = abc is not an integer");
  EXPECT_EQ(config_error([&] { get("2.5"); }), "train.steps = 2.5 is not an integer");
  EXPECT_EQ(config_error([&] { get("2.5e0"); }), "train.steps = 2.5e0 is not an integer");
  EXPECT_EQ(config_error([&] { get(""); }), "train.steps =  is not an integer");
  EXPECT_EQ(config_error([&] { get("1e30"); }), "train.steps = 1e30 is not an integer in the 64-bit range");
  EXPECT_EQ(config_error([&] { get("99999999999999999999"); }),
            "train.steps = 99999999999999999999 is not an integer in the 64-bit range");
  EXPECT_EQ(config_error([&] { get("3e6", Range::closed(1, 1000)); }),
            "train.steps = 3e6 is out of range: must be in [1, 1000]");
}

TEST(Config, BoolParsingAndErrors) {
  Config c;
  for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "1"}) {
    c.set("train.render", t);
    EXPECT_TRUE(c.get_bool("train.render", false)) << t;
  }
  for (const char* t : {"false", "False", "no", "NO", "0"}) {
    c.set("train.render", t);
    EXPECT_FALSE(c.get_bool("train.render", true)) << t;
  }
  c.set("train.render", "maybe");
  EXPECT_EQ(config_error([&] { c.get_bool("train.render", false); }),
            "train.render = maybe is not a boolean: must be one of true, false, yes, no, 1, 0");
  c.set("train.render", "2");
  EXPECT_EQ(config_error([&] { c.get_bool("train.render", false); }),
            "train.render = 2 is not a boolean: must be one of true, false, yes, no, 1, 0");
}

TEST(Config, StringAllowedList) {
  Config c;
  c.set("nn.activation", "relu");
  EXPECT_EQ(c.get_string("nn.activation", "tanh", {"tanh", "relu"}), "relu");
  c.set("nn.activation", "rleu");
  EXPECT_EQ(config_error([&] {
              c.get_string("nn.activation", "tanh", {"tanh", "relu"});
            }),
            "nn.activation = rleu is not allowed: must be one of tanh, relu (did you mean 'relu'?)");
  c.set("nn.activation", "sigmoid");
  EXPECT_EQ(config_error([&] {
              c.get_string("nn.activation", "tanh", {"tanh", "relu"});
            }),
            "nn.activation = sigmoid is not allowed: must be one of tanh, relu");
  c.set_list("nn.activation", {"tanh"});
  EXPECT_EQ(config_error([&] { c.get_string("nn.activation", "tanh"); }),
            "nn.activation = [tanh] must be a single value, not a list");
}

TEST(Config, ListElementErrorsNameTheIndex) {
  Config c;
  c.set_assignment("nn.hidden=[256, -1]");
  EXPECT_EQ(config_error([&] { c.get_int_list("nn.hidden", {}, Range::at_least(1)); }),
            "nn.hidden[1] = -1 is out of range: must be >= 1");
  c.set_assignment("nn.hidden=[256, 2.5]");
  EXPECT_EQ(config_error([&] { c.get_int_list("nn.hidden", {}); }), "nn.hidden[1] = 2.5 is not an integer");
  c.set_assignment("x.w=[0.5, 2]");
  EXPECT_EQ(config_error([&] { c.get_double_list("x.w", {}, Range::closed(0, 1)); }),
            "x.w[1] = 2 is out of range: must be in [0, 1]");
  c.set_assignment("x.w=3");  // a scalar read as a list is named without an index
  EXPECT_EQ(config_error([&] { c.get_double_list("x.w", {}, Range::closed(0, 1)); }),
            "x.w = 3 is out of range: must be in [0, 1]");
  c.set_assignment("x.names=[a, 'b c']");
  EXPECT_EQ(c.get_string_list("x.names", {}), (std::vector<std::string>{"a", "b c"}));
}

TEST(Config, UnknownKeysWithSuggestion) {
  auto c = Config::from_yaml_string("acerac: {alpah: 0.3, n: 2}\ntrain: {stpes: 10}\n");
  c.get_double("acerac.alpha", 0.5);
  c.get_int("acerac.n", 1);
  c.get_int("train.steps", 100);
  EXPECT_EQ(c.unused_keys(), (std::vector<std::string>{"acerac.alpah", "train.stpes"}));
  EXPECT_EQ(
      config_error([&] { c.check_all_used(); }),
      "unknown config keys: 'acerac.alpah' = 0.3 (did you mean 'acerac.alpha'?); 'train.stpes' = 10 (did "
      "you mean 'train.steps'?)");
  Config d;
  d.set("zzz.qqqqqq", "1");
  d.get_int("train.steps", 1);
  EXPECT_EQ(config_error([&] { d.check_all_used(); }), "unknown config key 'zzz.qqqqqq' = 1");
}

TEST(Config, DidYouMeanSuggestsCaseTypoAndTranspositionNeighboursOnly) {
  const std::vector<std::string> names{"Pendulum", "Hopper", "HalfCheetah", "Walker2d", "Ant"};
  EXPECT_EQ(did_you_mean("pendulm", names), "Pendulum");
  EXPECT_EQ(did_you_mean("hopper", names), "Hopper");
  EXPECT_EQ(did_you_mean("Walker2D", names), "Walker2d");
  EXPECT_EQ(did_you_mean("Halfcheeta", names), "HalfCheetah");
  EXPECT_EQ(did_you_mean("Hpoper", names), "Hopper");  // transposition
  EXPECT_FALSE(did_you_mean("CartPole", names).has_value());
  EXPECT_FALSE(did_you_mean("x", {}).has_value());
}

TEST(Config, MalformedYamlNamesSourceAndLine) {
  EXPECT_EQ(config_error([] {
              Config::from_yaml_string("train:\n  steps: [1, 2\n", "my.yaml");
            }).rfind("my.yaml:3:", 0),
            0u);
  const std::string m = config_error([] { Config::from_yaml_string("a: 1\nb: : 2\n", "x.yaml"); });
  EXPECT_EQ(m.rfind("x.yaml:2:", 0), 0u) << m;
  EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
  EXPECT_EQ(config_error([] { Config::from_yaml_string("- 1\n- 2\n", "l.yaml"); }),
            "l.yaml: the top level must be a map of sections (e.g. 'train: {steps: 1000}')");
  EXPECT_EQ(config_error([] { Config::from_yaml_string("a:\n  b: 1\n  b: 2\n", "d.yaml"); }),
            "d.yaml:3:3: duplicate key 'a.b'");
  EXPECT_EQ(config_error([] { Config::from_yaml_string("a:\n  b: [[1]]\n", "n.yaml"); }),
            "n.yaml:2:7: 'a.b': list elements must be plain values (numbers, names), not lists or maps");
}

TEST(Config, FileLoadingAndErrors) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("finerl_test_config_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "good.yaml").string(), bad = (dir / "bad.yaml").string();
  std::ofstream(good) << "train:\n  steps: 5\n";
  std::ofstream(bad) << "train:\n  steps: 5\n   seed: 1\n";
  EXPECT_EQ(Config::from_yaml_file(good).get_int("train.steps", 0), 5);
  const std::string m = config_error([&] { Config::from_yaml_file(bad); });
  EXPECT_EQ(m.rfind(bad + ":3:", 0), 0u) << m;
  const std::string missing = (dir / "missing.yaml").string();
  EXPECT_EQ(config_error([&] { Config::from_yaml_file(missing); }),
            "cannot read config file '" + missing + "': No such file or directory");
  // A directory, a device and an empty file are not configs (each would otherwise start a default run).
  EXPECT_EQ(config_error([&] { Config::from_yaml_file(dir.string()); }),
            "config file '" + dir.string() + "' is a directory, not a YAML file");
  EXPECT_EQ(config_error([&] { Config::from_yaml_file("/dev/null"); }),
            "config file '/dev/null' is not a regular file");
  const std::string empty = (dir / "empty.yaml").string();
  std::ofstream(empty) << "# nothing here\n";
  EXPECT_EQ(config_error([&] { Config::from_yaml_file(empty); }),
            "config file '" + empty + "' holds no settings (an empty YAML document)");
  std::filesystem::remove_all(dir);
}

TEST(Config, ToYamlIsNestedStableAndRoundTrips) {
  auto c = Config::from_yaml_string(R"(
train: {steps: 3e6, seed: 0}
acerac: {alpha: 0.5, hidden: [256, 256], name: "a: b", empty: "", t: "yes", nul: "null", q: "#x"}
)");
  c.get_double("sac.lr", 3e-4);
  c.get_int_list("nn.empty", {});
  c.get_string("env.name", "Pendulum");
  const std::string y = c.to_yaml();
  EXPECT_EQ(y.find("acerac:"), 0u) << y;  // sorted sections
  EXPECT_LT(y.find("env:"), y.find("nn:"));
  EXPECT_LT(y.find("nn:"), y.find("sac:"));
  EXPECT_LT(y.find("sac:"), y.find("train:"));
  EXPECT_NE(y.find("hidden: [256, 256]"), std::string::npos) << y;
  EXPECT_NE(y.find("  steps: 3e6"), std::string::npos) << y;
  const auto back = Config::from_yaml_string(y);
  EXPECT_EQ(back.keys(), c.keys());
  for (const auto& k : c.keys()) EXPECT_EQ(back.raw(k), c.raw(k)) << k;
  EXPECT_EQ(back.get_string("acerac.name", ""), "a: b");
  EXPECT_EQ(back.get_string("acerac.empty", "x"), "");
  EXPECT_EQ(back.get_string("acerac.nul", ""), "null");
  EXPECT_EQ(back.get_string("acerac.q", ""), "#x");
  EXPECT_TRUE(back.get_int_list("nn.empty", {1}).empty());
  EXPECT_EQ(back.to_yaml(), y);  // stable: a second round gives the same text
  EXPECT_EQ(Config().to_yaml(), "{}\n");
  EXPECT_TRUE(Config::from_yaml_string(Config().to_yaml()).keys().empty());
}

TEST(Config, FormatDoubleWritesShortestRoundTripTextAndYamlInfinity) {
  EXPECT_EQ(format_double(0.001), "0.001");
  EXPECT_EQ(format_double(1e-7), "1e-07");
  EXPECT_EQ(format_double(3.0), "3");
  EXPECT_EQ(format_double(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_double(3e6), "3000000");
  EXPECT_EQ(format_double(1e-5), "0.00001");
  EXPECT_EQ(format_double(1e20), "1e+20");
  EXPECT_EQ(format_double(-std::numeric_limits<double>::infinity()), "-.inf");
}

// Inputs the `config` fuzz target found (docs/testing.md, "Fuzzing"): bytes that are not UTF-8, and
// a carriage return ending a file, came back changed from the run's config.yaml, and a few lines of YAML aliases
// stood for a tree of 2^24 settings.
TEST(Config, ValuesMustBeUtf8Text) {
  EXPECT_EQ(config_error([] { Config::from_yaml_string("run: {note: \"a\xfft\"}\n"); }),
            "config key 'run.note': the value is not UTF-8 text (byte 0xff at offset 1)");
  Config c;
  EXPECT_EQ(config_error([&] { c.set_assignment("a.b=[x, \xc3]"); }),
            "config key 'a.b': the value is not UTF-8 text (byte 0xc3 at offset 0)");
  EXPECT_EQ(config_error([&] { c.set("a.c", "\xed\xa0\x80"); }),  // a UTF-16 surrogate
            "config key 'a.c': the value is not UTF-8 text (byte 0xed at offset 0)");
  EXPECT_EQ(
      config_error([] { Config::from_yaml_string("ps: 200\r"); }),
      "config key 'ps': the value has the control character 0x0d at offset 3 (values are text: tabs and "
      "newlines are the only control characters allowed)");
  EXPECT_EQ(Config::from_yaml_string("a: 1\r\nb: |\r\n  x\r\n").raw("b"), "x\n");  // CRLF files are fine
  c.set("a.d", "caf\xc3\xa9 \xf0\x9f\x99\x82\tx\ny");
  const Config back = Config::from_yaml_string(c.to_yaml());
  EXPECT_EQ(back.raw("a.d"), "caf\xc3\xa9 \xf0\x9f\x99\x82\tx\ny");
}

TEST(Config, AliasesThatExpandIntoAHugeTreeAreRefused) {
  std::string yaml = "l0: &l0 {x: 1, y: 2}\n";
  for (int i = 1; i < 24; ++i) {  // l<i>: &l<i> {p: *l<i-1>, q: *l<i-1>}: 2^24 settings
    char line[64];
    std::snprintf(line, sizeof line, "l%d: &l%d {p: *l%d, q: *l%d}\n", i, i, i - 1, i - 1);
    yaml += line;
  }
  EXPECT_EQ(config_error([&] { Config::from_yaml_string(yaml, "big.yaml"); }),
            "big.yaml: more than 10000 settings (YAML aliases that expand into a huge tree?)");
  const Config small = Config::from_yaml_string("a: &a {x: 1}\nb: *a\n");  // a plain alias still works
  EXPECT_EQ(small.raw("b.x"), "1");
}

TEST(Config, AnAliasThatContainsItselfIsRefusedNotWalkedForever) {
  // Found by the config fuzz target: the walk recursed until the stack overflowed.
  const std::string m = config_error([] { Config::from_yaml_string("a: &a {x: 1, p: *a}\n", "cycle.yaml"); });
  EXPECT_NE(m.find("cycle.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("'a.p.p.p."), std::string::npos) << m;
  EXPECT_NE(m.find("is nested more than 32 levels deep (a YAML alias that refers to itself?)"),
            std::string::npos)
      << m;
}

}  // namespace
}  // namespace finerl
