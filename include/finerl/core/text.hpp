#pragma once
// Small string helpers shared by the layers (names, keys and modes compare case-insensitively).
#include <cctype>
#include <string>

namespace finerl {

inline std::string to_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace finerl
