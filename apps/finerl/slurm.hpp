#pragma once
// The Slurm backend of `finerl grid` (docs/cluster.md): one sbatch array job per submission, one array task per
// plan cell (the array index is the cell index), each task running `finerl grid --cell $SLURM_ARRAY_TASK_ID`, so
// the decision of what a cell does (fresh, resume, skip) stays in src/train/grid.cpp. The submissions are
// recorded in <out>/.grid/slurm.json; `--status` combines them with squeue, sacct (where Slurm keeps
// accounting) and each run folder's status.json. Torch-free and CLI11-free, so tests/grid compiles it in.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "finerl/train/grid.hpp"
#include "finerl/train/plan.hpp"

namespace finerl::slurm {

// What the sbatch script asks Slurm for. Unset optionals are left to the cluster's defaults.
struct Options {
  std::optional<std::string> partition, time, mem;
  int cpus_per_task = 1;
  std::optional<int> max_parallel;  // the array's %K: at most K cells at once
  std::vector<std::string> sbatch_args;
  bool requeue = false;
  std::optional<int> signal_before_s;  // seconds before the limit for SIGUSR1; default: signal_lead_s()
};

// Slurm's --time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S. Returns seconds; throws UsageError naming --time.
int64_t parse_time_limit(const std::string& text);
// --mem: digits with an optional K/M/G/T suffix (Slurm's default unit is M). Throws UsageError naming --mem.
void check_mem(const std::string& text);
// --partition, --sbatch-arg: checked so that they stay one line of the script. Throw UsageError.
void check_partition(const std::string& text);
void check_sbatch_arg(const std::string& text);
// The lead of the --signal warning: 300 s, or a quarter of a time limit shorter than 20 minutes (at least 10 s).
int signal_lead_s(const Options& o);

// "0-3,5,7-8": the sorted, deduplicated indices as Slurm's --array ranges.
std::string array_spec(std::vector<int> cells);
// The inverse for a Slurm task list such as "3", "[0-3,5%2]" or "0-3:2" (steps honoured, %K ignored).
std::vector<int> parse_array_spec(const std::string& spec);

struct ScriptInputs {
  std::string exe, plan_path, out_dir, plan_name;  // absolute paths
  double scale = 1.0;
  bool retry_failed = false;
  std::vector<int> cells;
  std::string log_dir;  // where Slurm writes each task's output (%A_%a.out)
  std::string command;  // the finerl command that wrote the script (a comment)
};
std::string sbatch_script(const ScriptInputs& in, const Options& o);

// One submission of <out>/.grid/slurm.json.
struct Submission {
  std::string job_id, array, script, submitted_at;
  std::vector<int> cells;
};
struct Record {
  std::string plan_path;
  double scale = 1.0;
  Options options;  // of the latest submission (what --resubmit reuses)
  std::vector<Submission> submissions;
};
std::string record_path(const std::string& out_dir);
std::optional<Record> load_record(const std::string& out_dir);  // nullopt: never submitted
void save_record(const std::string& out_dir, const Record& r);
// The job of each cell's latest submission ("1234_5"); cells never submitted are absent.
std::map<int, std::string> latest_task_of_cells(const Record& r);

// A task's state as Slurm reports it.
struct TaskState {
  std::string state;      // PENDING, RUNNING, COMPLETED, CANCELLED, TIMEOUT, FAILED, OUT_OF_MEMORY, ...
  std::string reason;     // squeue's reason (pending: Resources, Priority, BeginTime, ...)
  std::string exit_code;  // sacct's "130:0"
  std::string source;     // "squeue" or "sacct"
};
// `squeue -h -r -t all -o %i|%T|%r` lines: "1234_5|PENDING|Resources". Unexpanded "1234_[1-3]" lines too.
std::map<std::string, TaskState> parse_squeue(const std::string& text);
// `sacct -n -P -X -o JobID,State,ExitCode` lines: "1234_5|CANCELLED by 0|0:15".
std::map<std::string, TaskState> parse_sacct(const std::string& text);
bool is_queued(const std::string& state);   // PENDING, REQUEUED, ... : will run without a resubmission
bool is_running(const std::string& state);  // RUNNING, COMPLETING, CONFIGURING, SUSPENDED, ...

// Runs argv (PATH lookup) and captures stdout + stderr. rc 127 with `missing` set when the command is not found.
struct CommandResult {
  int rc = -1;
  std::string out;
  bool missing = false;
};
CommandResult run_command(const std::vector<std::string>& argv);

// Slurm's view of the tasks of the given jobs: squeue for the jobs slurmctld still knows, sacct (if accounting
// is on) for the rest. `note` says what was unavailable (empty when both answered).
struct Query {
  std::map<std::string, TaskState> tasks;
  bool squeue_ok = false, sacct_ok = false;
  std::string note;
};
Query query_jobs(const std::vector<std::string>& job_ids);

// A cell as `finerl grid --status` reports it: done, running, pending (queued in Slurm), stopped (a folder that
// is neither finished nor failed nor queued: interrupted, cancelled, timed out, preempted or killed; the next
// grid or --resubmit resumes it), failed (status.json failed, or a Slurm failure such as OUT_OF_MEMORY), new
// (never started). `task` is its latest array task's Slurm state, null for the local backend or when Slurm no
// longer knows the task.
struct CellView {
  std::string state, reason;
};
CellView classify_cell(const RunStatus& run, bool lock_held, const TaskState* task);
inline const std::vector<std::string>& cell_states() {
  static const std::vector<std::string> s{"done", "running", "pending", "stopped", "failed", "new"};
  return s;
}

// sbatch --parsable SCRIPT; returns the job id. Throws IoError with sbatch's message.
std::string submit(const std::string& script_path);

}  // namespace finerl::slurm
