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

// The end of `finerl grid --help`: the Slurm workflow in four commands (docs/cluster.md has the rest).
inline const char* grid_help_footer() {
  return "Slurm (docs/cluster.md):\n"
         "  finerl grid --plan P --out /shared/runs/P --backend slurm --time 2-00:00:00 --mem 4G --requeue\n"
         "  finerl grid --plan P --out /shared/runs/P --status      done/running/pending/stopped/failed/new\n"
         "  finerl grid --plan P --out /shared/runs/P --resubmit    unfinished cells again; they resume\n"
         "  finerl report --runs /shared/runs/P --out report/\n"
         "A cell stops with a checkpoint (exit 130) on SIGINT, SIGTERM (scancel, preemption, the time\n"
         "limit) and on the SIGUSR1 the script asks for --signal-before seconds ahead of --time.";
}

}  // namespace finerl::cli
