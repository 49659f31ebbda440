#pragma once
// Grid runner: runs the cells of a Plan as parallel child processes of the finerl binary (`<exe> train ...`),
// each with `--threads` chosen so that jobs x threads fit the cores. A cell's folder decides what happens:
//   no folder                      -> fresh run
//   status.json state "finished"   -> skipped
//   checkpoints/latest.ckpt exists -> `finerl train --resume DIR` (interrupted, killed, or still marked
//   running) folder without a checkpoint    -> rerun from scratch with --force (it never got past its first
//   checkpoint) state "failed"                 -> skipped and reported (rerun with retry_failed: --force)
// A cell whose lock (<out>/.grid/<name>.lock, flock) is held by another grid process is skipped as "busy", so
// two grids (or cluster jobs) on one folder never run the same cell twice. Child output goes to
// <out>/.grid/<name>.out; the grid prints one line per start/finish. SIGINT, SIGTERM and SIGUSR1 are forwarded
// to the children (which checkpoint and exit 130); the grid then waits for them and returns 130. On a cluster
// each Slurm array task runs `finerl grid --cell K` (apps/finerl/slurm.hpp, docs/cluster.md).
#include <cstdint>
#include <string>
#include <vector>

#include "finerl/train/plan.hpp"

namespace finerl {

enum class CellState { fresh, finished, resume, restart, failed };
const char* to_string(CellState s);

// Reads <run_dir>/status.json and the checkpoint. Throws UsageError when the folder is a finished run of a
// different budget (status total_steps != expected_steps, e.g. a --scale 0.1 folder reused at full scale).
CellState inspect_cell(const std::string& run_dir, int64_t expected_steps);

// What a run folder says about itself, for `finerl grid --status`. Never throws: a torn or missing status.json
// leaves `state` empty.
struct RunStatus {
  bool exists = false, checkpoint = false;  // the folder; checkpoints/latest.ckpt
  std::string state, error, signal;         // status.json: running, finished, interrupted, failed
  int64_t env_step = -1, total_steps = -1;  // status.json (for "running": the step of the last checkpoint)
};
RunStatus read_run_status(const std::string& run_dir);

// True while a process holds the cell's lock (<out>/.grid/<name>.lock), i.e. a grid runs the cell now, on this
// machine or, on a shared filesystem whose locks reach every node, on another one.
bool cell_lock_held(const std::string& out_dir, const std::string& cell_name);

struct GridOptions {
  std::string out_dir;  // runs/<plan name> by default (the CLI decides)
  std::string exe;      // the finerl binary (the CLI passes /proc/self/exe resolved)
  int jobs = 1;         // parallel cells
  int threads = 0;      // per child; 0 = cores / jobs (at least 1)
  bool retry_failed = false;
};

int available_cores();  // CPUs this process may run on (sched_getaffinity), at least 1
int threads_per_job(int jobs, int cores);

struct GridSummary {
  int finished = 0, skipped = 0, failed = 0, busy = 0, interrupted = 0;
  bool signalled = false;  // SIGINT/SIGTERM arrived: remaining cells were not started
  int exit_code() const { return (interrupted || signalled) ? 130 : (failed ? 1 : 0); }
};

// Runs the given cells (indices into plan.cells); prints progress to stdout.
GridSummary run_grid(const Plan& plan, const std::vector<int>& cells, const GridOptions& opt);

}  // namespace finerl
