#pragma once
// Subcommand registry of the finerl CLI. Each cmd_*.cpp defines one subcommand and registers it with a static
// CommandRegistrar; main.cpp builds the CLI11 app from the registry (sorted by `order`).
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace finerl::cli {

struct Command {
  std::string name;
  std::string help;
  int order = 100;  // position in `finerl --help`
  // Adds options to `sub` and returns the action to run if this subcommand was chosen (returns the exit
  // code).
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

std::vector<Command>& command_registry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command c) { command_registry().push_back(std::move(c)); }
};

}  // namespace finerl::cli
