#pragma once
// The output file of a subcommand can be created (or appended to) now: fails before anything is loaded or
// written. A file created by the probe is removed again.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "finerl/core/error.hpp"

namespace finerl::cli {

inline void check_writable(const std::string& path, const char* flag) {
  namespace fs = std::filesystem;
  const auto parent = fs::absolute(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw UsageError(std::string(flag) + " " + path + ": folder " + parent.string() + " does not exist");
  if (fs::is_directory(path, ec)) throw UsageError(std::string(flag) + " " + path + " is a folder");
  const bool existed = fs::exists(path, ec);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw IoError(std::string(flag) + " " + path + ": cannot write in " + parent.string() + " (" +
                  std::strerror(errno) + ")");
  ::close(fd);
  if (!existed) fs::remove(path, ec);
}

}  // namespace finerl::cli
