// CLI-level tests: the built `finerl` runs plans/smoke.yaml through `finerl grid` (parallel, skip, resume
// after SIGINT) and `finerl report`. FINERL_EXE is the path of the finerl target (tests/grid/CMakeLists.txt).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "finerl/train/plan.hpp"
#include "finerl/train/report.hpp"

namespace fs = std::filesystem;

namespace finerl {
namespace {

std::string source_dir() {
  const char* s = std::getenv("FINERL_SOURCE_DIR");
  return s ? s : FINERL_TEST_SOURCE_DIR;
}
const std::string kExe = FINERL_EXE;

struct Result {
  int rc;
  std::string out;
};

Result sh(const std::string& cmd) {
  Result r{-1, ""};
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("finerl_test_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// metrics.csv without the wall-clock columns (steps_per_s, wall_time_s: the last two).
std::string metrics_without_clock(const fs::path& run) {
  std::istringstream in(slurp(run / "metrics.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    for (int i = 0; i < 2; ++i) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

const std::string plan() {
  return source_dir() + "/plans/smoke.yaml";
}

TEST(Cli, GridListsCellsWithCommands) {
  const fs::path out = temp_dir("list");
  const Result r = sh(kExe + " grid --plan " + plan() + " --list --jobs 2 --out " + out.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("0\tPendulum-d1-random-s0\tfresh\tfinerl train --algo random --env Pendulum "
                       "--time-divisor 1 --seed 0 --steps 2000 --out " +
                       (out / "Pendulum-d1-random-s0").string() + " --threads "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("3\tPendulum-d2-random-s1\tfresh\t"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--steps 4000"), std::string::npos);
  EXPECT_NE(r.out.find("train.eval_every=1000"), std::string::npos);  // 500 x d
  EXPECT_FALSE(fs::exists(out / "Pendulum-d1-random-s0"));            // --list runs nothing
  const Result bad = sh(kExe + " grid --plan " + plan() + " --cell 9 --out " + out.string());
  EXPECT_EQ(bad.rc, 2) << bad.out;
  EXPECT_NE(bad.out.find("--cell 9 is out of range"), std::string::npos) << bad.out;
  const Result missing = sh(kExe + " grid --plan /nonexistent.yaml");
  EXPECT_EQ(missing.rc, 2) << missing.out;
  fs::remove_all(out);
}

// Every cell is checked by `finerl train`'s rules (algo, preset, env, keys, ranges) before any runs; all bad
// cells are listed at once, and nothing is written.
TEST(Cli, GridValidatesEveryCellBeforeRunningAny) {
  const fs::path dir = temp_dir("validate"), out = dir / "runs";
  const fs::path plan_file = dir / "bad.yaml";
  std::ofstream(plan_file) << R"(
name: bad
algos: [random, nosuch, sac]
envs: [Pendulum]
time_divisors: [1, 2, 3]
seeds: 1
budget: {steps: 200, eval_every: 100, eval_episodes: 1}
preset: {sac: sac/nosuch}
overrides:
  - when: {algo: random, d: 2}
    set: {train.eval_episodez: 3}
  - when: {algo: random, d: 3}
    set: {random.update_every: 0}
)";
  for (const std::string mode : {" --scale 0.5", " --list"}) {
    const Result r = sh(kExe + " grid --plan " + plan_file.string() + " --out " + out.string() + mode);
    EXPECT_EQ(r.rc, 2) << mode << "\n" << r.out;
    EXPECT_NE(r.out.find("8 of 9 cells would be rejected by finerl train; nothing was run"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("cell 0 "), std::string::npos) << r.out;  // the one good cell
    EXPECT_NE(r.out.find("\n  cell 1 Pendulum-d1-nosuch-s0: unknown algorithm 'nosuch'"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\n  cell 2 Pendulum-d1-sac-s0: unknown preset 'sac/nosuch'"), std::string::npos)
        << r.out;
    EXPECT_NE(
        r.out.find("\n  cell 3 Pendulum-d2-random-s0: unknown config key 'train.eval_episodez' = 3 (did "
                   "you mean 'train.eval_episodes'?)"),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\n  cell 6 Pendulum-d3-random-s0: random.update_every = 0 is out of range"),
              std::string::npos)
        << r.out;
    for (const char* name :
         {"Pendulum-d2-nosuch-s0", "Pendulum-d2-sac-s0", "Pendulum-d3-nosuch-s0", "Pendulum-d3-sac-s0"})
      EXPECT_NE(r.out.find(name), std::string::npos) << name << "\n" << r.out;
    EXPECT_EQ(r.out.find("0\tPendulum-d1-random-s0\t"), std::string::npos) << r.out;  // no listing
    EXPECT_FALSE(fs::exists(out)) << mode;                                            // nothing written
  }
  // The good cell alone is listed.
  const Result one =
      sh(kExe + " grid --plan " + plan_file.string() + " --out " + out.string() + " --list --cell 0");
  EXPECT_EQ(one.rc, 0) << one.out;
  EXPECT_NE(one.out.find("0\tPendulum-d1-random-s0\tfresh\t"), std::string::npos) << one.out;
  fs::remove_all(dir);
}

// The shipped plans pass train's checks: the small plans whole, the MuJoCo plans on the cells that cover
// every algorithm and preset (all of tnnls.yaml takes a minute: each d = 10 cell allocates a 1-2 GB replay
// buffer).
TEST(Cli, ShippedPlansPassTrainsChecks) {
  const std::string dir = source_dir() + "/plans/";
  const fs::path out = temp_dir("shipped");
  const std::pair<const char*, const char*> plans[] = {
      {"smoke.yaml", ""},
      {"pendulum.yaml", ""},
      {"baselines_pendulum.yaml", ""},
      {"tnnls.yaml", " --cell 0 --cell 1 --cell 2 --cell 3 --cell 4"},
      {"susacer_ablation.yaml", " --cell 0 --cell 8"},
      {"susacer_comparison.yaml", " --cell 0 --cell 1 --cell 2 --cell 3"},
      {"acer_family_mujoco.yaml", " --cell 0 --cell 1 --cell 2"},
      {"sac_mujoco.yaml", " --cell 0"}};
  for (const auto& [file, cells] : plans) {
    const Result r =
        sh(kExe + " grid --plan " + dir + file + " --list --scale 0.1 --out " + out.string() + cells);
    EXPECT_EQ(r.rc, 0) << file << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(out / ".grid"));
  fs::remove_all(out);
}

TEST(Cli, GridScaleMustBeAPositiveFiniteNumber) {
  for (const char* bad : {"0", "-1", "nan", "inf", "1e-400", "x"}) {
    const Result r = sh(kExe + " grid --plan " + plan() + " --list --scale " + bad);
    EXPECT_EQ(r.rc, 2) << bad << "\n" << r.out;
    EXPECT_NE(r.out.find("must be a finite number > 0"), std::string::npos) << bad << "\n" << r.out;
    EXPECT_LT(r.out.size(), 200u) << r.out;  // CLI::PositiveNumber printed its range with 300-digit numbers
  }
  EXPECT_EQ(sh(kExe + " grid --plan " + plan() + " --list --scale 1e-3").rc, 0);
}

TEST(Cli, GridHelpShowsDefaults) {
  const Result r = sh(kExe + " grid --help");
  ASSERT_EQ(r.rc, 0) << r.out;
  auto line = [&](const std::string& opt) {  // the option's help entry (it may wrap onto a second line)
    const size_t at = r.out.find("  " + opt + " ");
    return at == std::string::npos ? std::string() : r.out.substr(at, r.out.find("\n  -", at) - at);
  };
  EXPECT_NE(line("-j,--jobs").find("[default: 1]"), std::string::npos) << r.out;
  EXPECT_NE(line("--scale").find("[default: 1]"), std::string::npos) << r.out;
  EXPECT_NE(line("--threads").find("[default: cores / jobs"), std::string::npos) << r.out;
  EXPECT_NE(line("--out").find("[default: runs/<plan name>[-scale<F>]]"), std::string::npos) << r.out;
  EXPECT_NE(line("--cell").find("[default: all cells]"), std::string::npos) << r.out;
}

TEST(Cli, GridRunsSkipsAndReports) {
  const fs::path out = temp_dir("run");
  const Result r = sh(kExe + " grid --plan " + plan() + " --jobs 2 --out " + out.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("2 jobs x 1 threads"), std::string::npos) << r.out;
  const Plan p = load_plan(plan());
  for (const auto& c : p.cells) {
    const fs::path run = out / c.name;
    ASSERT_TRUE(fs::exists(run / "status.json")) << c.name << "\n" << r.out;
    EXPECT_NE(slurp(run / "status.json").find("finished"), std::string::npos) << c.name;
    const RunData d = load_run(run.string());
    EXPECT_EQ(d.time_divisor, c.time_divisor);
    EXPECT_EQ(d.seed, c.seed);
    ASSERT_FALSE(d.rows.empty());
    EXPECT_EQ(d.column("env_step").back(), static_cast<double>(c.steps)) << c.name;
  }
  // Second call: everything finished -> nothing runs.
  const Result again = sh(kExe + " grid --plan " + plan() + " --jobs 2 --out " + out.string());
  EXPECT_EQ(again.rc, 0) << again.out;
  EXPECT_NE(again.out.find("0 finished now, 4 already done"), std::string::npos) << again.out;
  // A scaled plan must not reuse these folders.
  const Result scaled = sh(kExe + " grid --plan " + plan() + " --scale 0.5 --out " + out.string());
  EXPECT_NE(scaled.rc, 0);
  EXPECT_NE(scaled.out.find("another --scale"), std::string::npos) << scaled.out;

  // Report over the grid folder: two groups (d = 1, d = 2) of two seeds, figures drawn.
  const fs::path rep = out / "report";
  const Result rr = sh(kExe + " report --runs " + out.string() + " --out " + rep.string());
  ASSERT_EQ(rr.rc, 0) << rr.out;
  EXPECT_NE(rr.out.find("4 runs, 2 groups"), std::string::npos) << rr.out;
  for (const char* f : {"report.md", "results.csv", "tables/final.md", "tables/aulc.md",
                        "curves/Pendulum-d1.png", "curves/Pendulum-d2.png", "curves/Pendulum-all-d.png"})
    EXPECT_TRUE(fs::exists(rep / f)) << f << "\n" << rr.out;
  // The table's final return is the mean over the two seeds' last evaluations.
  std::vector<RunData> d1;
  for (const auto& c : p.cells)
    if (c.time_divisor == 1) d1.push_back(load_run((out / c.name).string()));
  ASSERT_EQ(d1.size(), 2u);
  const auto groups = analyse_runs(d1);
  ASSERT_EQ(groups.size(), 1u);
  const double expect =
      0.5 * (d1[0].column("eval_return_mean").back() + d1[1].column("eval_return_mean").back());
  EXPECT_DOUBLE_EQ(groups[0].final_return.mean, expect);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f ± ", expect);
  EXPECT_NE(slurp(rep / "tables" / "final.md").find(buf), std::string::npos)
      << slurp(rep / "tables" / "final.md");
  fs::remove_all(out);
}

TEST(Cli, InterruptedGridResumesToTheSameMetrics) {
  // One long cell (--scale 5000: 1e7 random-agent steps, about 3 s; eval every 2.5e6): SIGINT the grid
  // mid-run, rerun it, and compare the metrics with an uninterrupted run of the same cell.
  const fs::path out = temp_dir("resume"), ref = temp_dir("resume_ref");
  const std::string cmd_tail = " grid --plan " + plan() + " --cell 0 --scale 5000 --threads 1 --out ";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out.string(), pl = plan();
    ::execl(kExe.c_str(), kExe.c_str(), "grid", "--plan", pl.c_str(), "--cell", "0", "--scale", "5000",
            "--threads", "1", "--out", o.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path run = out / "Pendulum-d1-random-s0";
  const auto t0 = std::chrono::steady_clock::now();
  // Wait for the first post-start evaluation row (header + step 0 + step 2500000).
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    if (fs::exists(run / "metrics.csv")) {
      const std::string m = slurp(run / "metrics.csv");
      if (std::count(m.begin(), m.end(), '\n') >= 3) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGINT);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  const int rc = WEXITSTATUS(st);
  const std::string status = slurp(run / "status.json");
  if (rc == 0) {
    GTEST_SKIP() << "the run finished before SIGINT arrived; status " << status;
  }
  EXPECT_EQ(rc, 130) << status;
  EXPECT_NE(status.find("interrupted"), std::string::npos) << status;
  const Result resumed = sh(kExe + cmd_tail + out.string());
  ASSERT_EQ(resumed.rc, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("(resume)"), std::string::npos) << resumed.out;
  const Result full = sh(kExe + cmd_tail + ref.string());
  ASSERT_EQ(full.rc, 0) << full.out;
  EXPECT_EQ(metrics_without_clock(run), metrics_without_clock(ref / "Pendulum-d1-random-s0"));
  fs::remove_all(out);
  fs::remove_all(ref);
}

// The first line of `text` that starts with `prefix` ("" if none).
std::string line_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

// A directory of stand-ins for Slurm's commands: sbatch records its arguments and answers a job id, squeue prints
// squeue.out, sacct fails as it does without accounting, scontrol reports MaxArraySize.
fs::path fake_slurm(const fs::path& dir, const std::string& squeue_out) {
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  auto write = [&](const char* name, const std::string& body) {
    std::ofstream(bin / name) << "#!/bin/sh\n" << body;
    fs::permissions(bin / name, fs::perms::owner_all);
  };
  write("sbatch", "echo \"$@\" >> " + (dir / "sbatch.args").string() + "\necho 4242\n");
  std::ofstream(dir / "squeue.out") << squeue_out;
  write("squeue", "cat " + (dir / "squeue.out").string() + "\n");
  write("sacct", "echo 'Slurm accounting storage is disabled'\nexit 1\n");
  write("scontrol", "echo 'MaxArraySize            = 1001'\n");
  return bin;
}

TEST(Cli, GridSlurmSubmitsUnfinishedCellsAndRecordsTheJob) {
  const fs::path dir = temp_dir("slurm_submit"), out = dir / "runs";
  // Cell 0 finished locally first: it must not be submitted.
  ASSERT_EQ(sh(kExe + " grid --plan " + plan() + " --cell 0 --out " + out.string()).rc, 0);
  const fs::path bin = fake_slurm(dir, "");
  const std::string env = "PATH=" + bin.string() + ":$PATH ";
  const std::string base = env + kExe + " grid --plan " + plan() + " --out " + out.string();
  const Result dry = sh(base + " --backend slurm --time 1:00:00 --dry-run");
  ASSERT_EQ(dry.rc, 0) << dry.out;
  EXPECT_NE(dry.out.find("1 done, 0 queued or running in Slurm, 0 failed, 0 busy, 3 to submit"),
            std::string::npos)
      << dry.out;
  EXPECT_NE(dry.out.find("--dry-run: not submitted"), std::string::npos) << dry.out;
  EXPECT_FALSE(fs::exists(dir / "sbatch.args"));
  EXPECT_FALSE(fs::exists(out / ".grid" / "slurm.json"));

  const Result sub =
      sh(base + " --backend slurm --time 1:00:00 --mem 2G --max-parallel 2 --requeue --partition cpu");
  ASSERT_EQ(sub.rc, 0) << sub.out;
  EXPECT_NE(sub.out.find("submitted job 4242: 3 cells (array 1-3)"), std::string::npos) << sub.out;
  const std::string script = slurp(out / ".grid" / "slurm" / "submit-1.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=1-3%2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=cpu\n"), std::string::npos) << script;
  EXPECT_NE(script.find(" grid --plan " + fs::absolute(plan()).lexically_normal().string() + " --out " +
                        fs::absolute(out).lexically_normal().string() + " --cell \"$cell\" --threads 1 &"),
            std::string::npos)
      << script;
  EXPECT_NE(slurp(dir / "sbatch.args").find("--parsable " + (out / ".grid/slurm/submit-1.sbatch").string()),
            std::string::npos);
  const std::string record = slurp(out / ".grid" / "slurm.json");
  EXPECT_NE(record.find("\"job_id\": \"4242\""), std::string::npos) << record;
  EXPECT_NE(record.find("\"time\": \"1:00:00\""), std::string::npos) << record;

  // Slurm runs cell 1, queues 2 and 3: --status says so, and a resubmission finds nothing to submit.
  std::ofstream(dir / "squeue.out") << "4242_1|RUNNING|None\n4242_[2-3%2]|PENDING|JobArrayTaskLimit\n";
  const Result st = sh(base + " --status");
  ASSERT_EQ(st.rc, 0) << st.out;
  EXPECT_NE(st.out.find("# 1 done, 1 running, 2 pending, 0 stopped, 0 failed, 0 new"), std::string::npos)
      << st.out;
  const std::string line3 = line_starting(st.out, "3 ");
  EXPECT_NE(line3.find("pending"), std::string::npos) << st.out;
  EXPECT_NE(line3.find("4242_3"), std::string::npos) << st.out;
  EXPECT_NE(line3.find("JobArrayTaskLimit"), std::string::npos) << st.out;
  EXPECT_NE(st.out.find("# note: sacct is unavailable (Slurm accounting storage is disabled)"),
            std::string::npos)
      << st.out;
  const Result again = sh(base + " --resubmit");
  ASSERT_EQ(again.rc, 0) << again.out;
  EXPECT_NE(again.out.find("nothing to submit"), std::string::npos) << again.out;

  // The tasks ended without running the cells (squeue forgets them): --resubmit submits all three again, with the
  // recorded options and a new --time.
  std::ofstream(dir / "squeue.out") << "";
  const Result re = sh(base + " --resubmit --time 2:00:00");
  ASSERT_EQ(re.rc, 0) << re.out;
  EXPECT_NE(re.out.find("3 cells (array 1-3)"), std::string::npos) << re.out;
  const std::string script2 = slurp(out / ".grid" / "slurm" / "submit-2.sbatch");
  EXPECT_NE(script2.find("#SBATCH --time=2:00:00\n"), std::string::npos) << script2;
  EXPECT_NE(script2.find("#SBATCH --mem=2G\n"), std::string::npos) << script2;
  EXPECT_NE(script2.find("#SBATCH --requeue\n"), std::string::npos) << script2;
  const Result st2 = sh(base + " --status");
  EXPECT_NE(st2.out.find("# 1 done, 0 running, 0 pending, 0 stopped, 0 failed, 3 new"), std::string::npos)
      << st2.out;
  fs::remove_all(dir);
}

TEST(Cli, GridSlurmFlagsAreCheckedWithClearMessages) {
  const fs::path dir = temp_dir("slurm_flags"), out = dir / "runs";
  const std::string base = kExe + " grid --plan " + plan() + " --out " + out.string();
  const std::pair<std::string, std::string> cases[] = {
      {" --backend slurm --time 1:60:00 --dry-run", "--time '1:60:00' has minutes or seconds >= 60"},
      {" --backend slurm --mem 4GB --dry-run", "--mem '4GB' is not a memory size"},
      {" --backend slurm --jobs 2 --dry-run", "--jobs is the local backend's parallelism"},
      {" --partition cpu", "--partition applies to --backend slurm"},
      {" --backend slurm --time 0:01:00 --signal-before 60 --dry-run", "--signal-before 60 is out of range"},
      {" --backend slurm --threads 2 --cpus-per-task 1 --dry-run",
       "--threads 2 and --cpus-per-task 1 differ"},
      {" --backend slurm --sbatch-arg=account --dry-run", "--sbatch-arg 'account' is not an sbatch option"},
      {" --backend pbs", "--backend"},
      {" --resubmit", "--resubmit: " + (out / ".grid" / "slurm.json").string() + " does not exist"},
      {" --status --backend slurm", "--status only reports"}};
  for (const auto& [flags, message] : cases) {
    const Result r = sh(base + flags);
    EXPECT_EQ(r.rc, 2) << flags << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << flags << "\n" << r.out;
  }
  // No sbatch on PATH: said so, nothing recorded.
  const Result none = sh("PATH=/nonexistent " + base + " --backend slurm");
  EXPECT_EQ(none.rc, 1) << none.out;
  EXPECT_NE(none.out.find("sbatch not found on PATH"), std::string::npos) << none.out;
  EXPECT_FALSE(fs::exists(out / ".grid" / "slurm.json"));
  const Result help = sh(kExe + " grid --help");
  for (const char* f :
       {"--backend", "--partition", "--time", "--cpus-per-task", "--mem", "--max-parallel", "--sbatch-arg",
        "--requeue", "--resubmit", "--status", "--signal-before", "docs/cluster.md"})
    EXPECT_NE(help.out.find(f), std::string::npos) << f;
  fs::remove_all(dir);
}

// --status for the local backend: the run folders and the locks.
TEST(Cli, GridStatusOfALocalGrid) {
  const fs::path out = temp_dir("status_local");
  ASSERT_EQ(sh(kExe + " grid --plan " + plan() + " --cell 0 --cell 2 --out " + out.string()).rc, 0);
  // Cell 1 stopped by a signal (as the trainer leaves it), cell 2's status says failed.
  fs::create_directories(out / "Pendulum-d2-random-s0" / "checkpoints");
  std::ofstream(out / "Pendulum-d2-random-s0" / "checkpoints" / "latest.ckpt") << "x";
  std::ofstream(out / "Pendulum-d2-random-s0" / "status.json")
      << R"({"state": "interrupted", "env_step": 1500, "total_steps": 4000, "signal": "SIGTERM"})";
  std::ofstream(out / "Pendulum-d1-random-s1" / "status.json")
      << R"({"state": "failed", "env_step": 7, "total_steps": 2000, "error": "disk full"})";
  const Result r = sh(kExe + " grid --plan " + plan() + " --out " + out.string() + " --status");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("backend local"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# 1 done, 0 running, 0 pending, 1 stopped, 1 failed, 1 new"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("stopped by SIGTERM at env step 1500 with a checkpoint"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("disk full at env step 7"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2000/2000"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("note:"), std::string::npos) << r.out;
  fs::remove_all(out);
}

}  // namespace
}  // namespace finerl
