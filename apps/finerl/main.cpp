// finerl command-line tool: parses, validates and dispatches; no algorithm logic lives here.
#include <algorithm>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "finerl/core/error.hpp"
#include "finerl/nn/allocator.hpp"
#include "finerl/nn/cpu_kernels.hpp"

namespace finerl::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}
}  // namespace finerl::cli

int main(int argc, char** argv) {
  using namespace finerl;
  try {
    nn::configure_cpu_kernels();  // before any BLAS call or kernel dispatch (nn/cpu_kernels.hpp says why)
  } catch (const UsageError& e) {
    std::fprintf(stderr, "finerl: %s\n", e.what());
    return 2;
  }
  nn::configure_allocator();  // before any tensor exists (nn/allocator.hpp says why)
  CLI::App app{"finerl: reinforcement learning for continuous control in fine time discretization"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "finerl 0.1.0");
  auto commands = cli::command_registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::function<int()> action;
  for (auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    auto run = c.setup(*sub);
    sub->callback([&action, run] { action = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "finerl: %s (see finerl --help)\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "finerl: %s\n", e.what());
    return 2;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "finerl: %s\n", e.what());
    return 2;
  }
  if (!action) return 2;
  try {
    return action();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "finerl: %s\n", e.what());
    return 2;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "finerl: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finerl: error: %s\n", e.what());
    return 1;
  }
}
