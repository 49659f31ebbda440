// libFuzzer target `plan`: an experiment plan (finerl grid --plan; docs/reproduce.md) through parse_plan and
// the expansion of every cell into `finerl train` arguments: train_args, shell_quote (the printed commands)
// and each cell's --set overrides applied to a Config as `finerl train` applies them. A first line "# scale:
// <x>" (a YAML comment) is passed as --scale.
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

#include "finerl/core/config.hpp"
#include "finerl/train/plan.hpp"
#include "fuzz_common.hpp"

namespace {

using finerl::fuzz::check;
using finerl::fuzz::documented;

double scale_of(const std::string& text) {
  const std::string tag = "# scale:";
  if (text.compare(0, tag.size(), tag) != 0) return 1.0;
  return std::strtod(text.c_str() + tag.size(), nullptr);  // parse_plan refuses a bad --scale itself
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(finerl::fuzz::as_text(data, size));
  finerl::Plan plan;
  if (!documented("parse_plan", [&] { plan = finerl::parse_plan(text, "fuzz.yaml", scale_of(text)); }))
    return 0;
  check(!plan.cells.empty(), "parse_plan returned a plan without cells");
  std::set<std::string> names;
  size_t n = 0;
  for (const auto& cell : plan.cells) {
    check(cell.steps >= 1 && cell.eval_every >= 1 && cell.time_divisor >= 1 && cell.seed >= 0,
          "cell " + cell.name + " has an out-of-range budget, divisor or seed");
    check(names.insert(cell.name).second, "two cells named " + cell.name);
    if (++n > 256) continue;  // the expansion below is per cell: a few hundred show every code path
    const auto args = finerl::train_args(cell, "runs/" + plan.name + "/" + cell.name, 2);
    std::string shown;
    for (const auto& a : args) shown += finerl::shell_quote(a) + " ";
    finerl::Config cfg;
    for (const auto& [key, value] : cell.sets)
      documented("the cell's --set", [&] { cfg.set_assignment(key + "=" + value); });
  }
  return 0;
}
