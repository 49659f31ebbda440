#pragma once
// Error types. Every user-facing failure is one of these, with a message that names the field, the bad value
// and what would have been accepted. The CLI maps UsageError/ConfigError to exit code 2, everything else
// to 1.
#include <stdexcept>
#include <string>

namespace finerl {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Invalid configuration value or unknown key ("acerac.alpha = 1.5: must be in [0, 1)").
struct ConfigError : Error {
  using Error::Error;
};
// Misuse of the command line or of an API (unknown env/algo name, existing run dir without --force ...).
struct UsageError : Error {
  using Error::Error;
};
// Missing, truncated, corrupt or mismatched checkpoint / archive.
struct CheckpointError : Error {
  using Error::Error;
};
// Invalid data handed to an env (NaN action, wrong size) or an env that cannot continue.
struct EnvError : Error {
  using Error::Error;
};
// Training produced a non-finite action or loss (a step size far too large, usually). The message names the
// env step, the update and the last losses.
struct DivergedError : Error {
  using Error::Error;
};
// Filesystem problems (unwritable output directory ...).
struct IoError : Error {
  using Error::Error;
};

}  // namespace finerl
