#pragma once
// Episode returns as `finerl eval` and `finerl render` print them: two decimals, comma-separated.
#include <fmt/format.h>

#include <string>
#include <vector>

namespace finerl::cli {

inline std::string format_return(double r) {
  return fmt::format("{:.2f}", r);
}

// "-150.12, -148.00"
inline std::string format_returns(const std::vector<double>& returns) {
  std::string out;
  for (double r : returns) out += (out.empty() ? "" : ", ") + format_return(r);
  return out;
}

}  // namespace finerl::cli
