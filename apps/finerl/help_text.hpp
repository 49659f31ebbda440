#pragma once
// Option help with its default, in the style every subcommand's --help uses: "Number of test episodes
// [default: 10]". The value is formatted from the option's variable, so the help cannot drift from the code.
#include <fmt/format.h>

#include <string>

namespace finerl::cli {

template <class T>
std::string with_default(const std::string& help, const T& value) {
  return help + " [default: " + fmt::format("{}", value) + "]";
}

}  // namespace finerl::cli
