// libFuzzer target `set`: `--set key=value` overrides (docs/usage.md, "Configuration"). Every input line is
// one assignment for Config::set_assignment, applied over a small preset-like base; then every key is read
// with every typed getter (a getter may refuse a value of another type only with ConfigError), the defaults
// are merged in and the resolved tree must read back from its own config.yaml.
#include <cstdint>
#include <string>
#include <vector>

#include "finerl/core/config.hpp"
#include "fuzz_common.hpp"

namespace {

using finerl::Config;
using finerl::Range;
using finerl::fuzz::check;
using finerl::fuzz::documented;

const char* const kBase =
    "run: {algo: acerac, env: Hopper}\n"
    "train: {steps: 3e6, eval_every: 30000}\n"
    "acerac: {alpha: 0.5, n: 10, hidden: [256, 256]}\n";

void read_everything(const Config& c, const std::string& key) {
  // Reading a key records it as used; each getter on a fresh copy, so one type does not shadow another.
  documented("get_double", [&] { Config(c).get_double(key, 0.5, Range::half_open(0, 1)); });
  documented("get_double any", [&] { Config(c).get_double(key, 0.5); });
  documented("get_int", [&] { Config(c).get_int(key, 3, Range::at_least(1)); });
  documented("get_int any", [&] { Config(c).get_int(key, 3); });
  documented("get_bool", [&] { Config(c).get_bool(key, true); });
  documented("get_string", [&] { Config(c).get_string(key, "auto", {"auto", "tty", "plain", "none"}); });
  documented("get_string any", [&] { Config(c).get_string(key, ""); });
  documented("get_int_list", [&] { Config(c).get_int_list(key, {64, 64}, Range::at_least(1)); });
  documented("get_double_list", [&] { Config(c).get_double_list(key, {0.1}, Range::positive()); });
  documented("get_string_list", [&] { Config(c).get_string_list(key, {}); });
  documented("raw", [&] { c.raw(key); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(finerl::fuzz::as_text(data, size));
  Config cfg;
  Config base = Config::from_yaml_string(kBase, "base");
  std::vector<std::string> lines;
  for (size_t start = 0; start <= text.size() && lines.size() < 64;) {
    const size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  for (const auto& line : lines) documented("set_assignment", [&] { cfg.set_assignment(line); });
  for (const auto& key : cfg.keys()) read_everything(cfg, key);
  documented("merge_defaults", [&] { cfg.merge_defaults(base); });
  for (const auto& key : cfg.keys())
    documented("did_you_mean", [&] { finerl::did_you_mean(key, base.keys()); });
  documented("check_all_used", [&] { Config(cfg).check_all_used(); });
  const std::string yaml = cfg.to_yaml();
  Config back;
  try {
    back = Config::from_yaml_string(yaml, "config.yaml");
  } catch (const finerl::Error& e) {
    finerl::fuzz::fail(std::string("the resolved config.yaml does not read back: ") + e.what() + "\n" + yaml);
  }
  check(back.to_yaml() == yaml, "the resolved config.yaml reads back as another tree:\n" + yaml);
  return 0;
}
