// finerl list envs|algos|presets
#include <cstdio>

#include "commands.hpp"
#include "finerl/algo/presets.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/env/registry.hpp"

namespace finerl::cli {
namespace {
const CommandRegistrar reg{{"list", "List registered envs, algorithms or presets", 90, [](CLI::App& sub) {
                              auto what = std::make_shared<std::string>();
                              sub.add_option("what", *what, "envs | algos | presets")
                                  ->required()
                                  ->check(CLI::IsMember({"envs", "algos", "presets"}));
                              return std::function<int()>([what] {
                                if (*what == "envs") {
                                  for (const auto& e : env_registry())
                                    std::printf("%-14s %s\n", e.name.c_str(), e.description.c_str());
                                } else if (*what == "algos") {
                                  for (const auto& a : list_agents())
                                    std::printf("%-12s %s\n", a.name.c_str(), a.description.c_str());
                                } else {
                                  for (const auto& p : list_presets())
                                    std::printf("%-28s %-11s %s\n", p.name.c_str(), p.algo.c_str(),
                                                p.description.c_str());
                                }
                                return 0;
                              });
                            }}};
}  // namespace
}  // namespace finerl::cli
