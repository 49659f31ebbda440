#pragma once
// Shared pieces of the libFuzzer targets (docs/testing.md, "Fuzzing"). A target feeds its input to a parser
// of user-supplied files; the parser may refuse it only with one of finerl's documented exceptions
// (finerl::Error and its subclasses, core/error.hpp). Anything else is a bug the run must report: another
// exception, a crash, a sanitizer report, a hang (-timeout) or an allocation over -malloc_limit_mb /
// -rss_limit_mb.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>

#include "finerl/core/error.hpp"

namespace finerl::fuzz {

// Stops the run with a report that names what went wrong (libFuzzer then saves the input as a crash).
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "\nfinerl fuzz: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Runs `f`; a finerl::Error means the input was refused as documented (returns false). Any other exception
// fails the run, naming its type and message.
template <class F>
bool documented(const char* what, F&& f) {
  try {
    f();
    return true;
  } catch (const Error&) {
    return false;
  } catch (const std::exception& e) {
    fail(std::string(what) + ": undocumented exception " + typeid(e).name() + ": " + e.what());
  } catch (...) {
    fail(std::string(what) + ": an exception that is not a std::exception");
  }
}

// As documented(), for an API that also documents std::invalid_argument.
template <class F>
bool documented_or_invalid_argument(const char* what, F&& f) {
  return documented(what, [&] {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      throw Error(e.what());
    }
  });
}

// A property the parser promises (a round trip, a state left unchanged ...) does not hold.
inline void check(bool ok, const std::string& what) {
  if (!ok) fail("property violated: " + what);
}

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace finerl::fuzz
