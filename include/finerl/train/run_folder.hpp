#pragma once
// The files of a run folder (docs/usage.md, "The run folder"), named once: `train --force` removes exactly
// these before starting, so nothing of an old run (an eval.json, a stale policy) survives beside a new one.
#include <array>
#include <string>
#include <string_view>

namespace finerl {

// Files the trainer, `finerl eval` and `finerl render` write at the top of a run folder.
inline constexpr std::array<std::string_view, 7> kRunFolderFiles = {
    "config.yaml", "metrics.csv", "metrics.jsonl", "log.txt", "status.json", "policy.pt", "eval.json"};
// Subfolder of checkpoints (latest.ckpt, best.ckpt).
inline constexpr std::string_view kCheckpointDir = "checkpoints";

// True if `dir` holds any part of a run.
bool holds_run(const std::string& dir);
// Removes every run-folder file, the checkpoints folder and leftover *.tmp files of atomic writes; leaves
// anything else (a user's notes) alone. Throws IoError naming the path it could not remove.
void clear_run(const std::string& dir);

}  // namespace finerl
