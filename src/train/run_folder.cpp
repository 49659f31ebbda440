#include "finerl/train/run_folder.hpp"

#include <filesystem>

#include "finerl/core/error.hpp"

namespace finerl {
namespace fs = std::filesystem;

bool holds_run(const std::string& dir) {
  std::error_code ec;
  for (const auto f : kRunFolderFiles)
    if (fs::exists(fs::path(dir) / f, ec)) return true;
  return fs::exists(fs::path(dir) / kCheckpointDir, ec);
}

void clear_run(const std::string& dir) {
  std::error_code ec;
  auto remove = [&](const fs::path& p) {
    fs::remove_all(p, ec);
    if (ec) throw IoError("cannot remove '" + p.string() + "' of the old run: " + ec.message());
  };
  for (const auto f : kRunFolderFiles) remove(fs::path(dir) / f);
  remove(fs::path(dir) / kCheckpointDir);
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".tmp") remove(it->path());
}

}  // namespace finerl
