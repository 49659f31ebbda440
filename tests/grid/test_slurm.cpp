// The Slurm backend's pieces without a cluster (apps/finerl/slurm.cpp): --time/--mem checks, array ranges,
// the sbatch script, the record, squeue/sacct parsing and the cell states of --status. The real Slurm run is
// tests/slurm/slurm-test.sh (ctest: slurm_grid).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "finerl/core/error.hpp"
#include "slurm.hpp"

namespace fs = std::filesystem;

namespace finerl::slurm {
namespace {

TEST(Slurm, TimeLimitFormats) {
  EXPECT_EQ(parse_time_limit("12:00:00"), 12 * 3600);
  EXPECT_EQ(parse_time_limit("0:30:05"), 30 * 60 + 5);
  EXPECT_EQ(parse_time_limit("90"), 90 * 60);  // minutes
  EXPECT_EQ(parse_time_limit("5:30"), 5 * 60 + 30);
  EXPECT_EQ(parse_time_limit("2-00:00:00"), 2 * 86400);
  EXPECT_EQ(parse_time_limit("1-12"), 86400 + 12 * 3600);
  EXPECT_EQ(parse_time_limit("1-0:30"), 86400 + 30 * 60);
  EXPECT_EQ(parse_time_limit("48:00:00"), 48 * 3600);  // hours may exceed 24 without a day count
  for (const char* bad : {"", "1:2:3:4", "1:60:00", "12:00:61", "1-24:00:00", "abc", "-1", "1-", "0",
                          "0:00:00", "1h", "99999999999"}) {
    try {
      parse_time_limit(bad);
      ADD_FAILURE() << "accepted --time '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--time '" + std::string(bad) + "'"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("[D-]HH:MM:SS"), std::string::npos) << e.what();
    }
  }
}

TEST(Slurm, MemPartitionAndSbatchArgChecks) {
  for (const char* ok : {"4G", "3500", "3500M", "1T", "512k"}) EXPECT_NO_THROW(check_mem(ok)) << ok;
  for (const char* bad : {"", "G", "4GB", "-1", "0", "1.5G"}) EXPECT_THROW(check_mem(bad), UsageError) << bad;
  EXPECT_NO_THROW(check_partition("cpu,long"));
  for (const char* bad : {"", "a b", "x\ny", "$(rm)"}) EXPECT_THROW(check_partition(bad), UsageError) << bad;
  EXPECT_NO_THROW(check_sbatch_arg("--account=proj"));
  for (const char* bad : {"account=proj", "-", "--a\n#SBATCH --b"})
    EXPECT_THROW(check_sbatch_arg(bad), UsageError) << bad;
}

TEST(Slurm, SignalLead) {
  Options o;
  EXPECT_EQ(signal_lead_s(o), 300);
  o.time = "0:10:00";  // under 20 min: a quarter
  EXPECT_EQ(signal_lead_s(o), 150);
  o.time = "1";
  EXPECT_EQ(signal_lead_s(o), 15);
  o.time = "12:00:00";
  EXPECT_EQ(signal_lead_s(o), 300);
  o.signal_before_s = 600;
  EXPECT_EQ(signal_lead_s(o), 600);
  o.time = "0:05:00";
  EXPECT_THROW(signal_lead_s(o), UsageError);  // not before the limit
}

TEST(Slurm, ArraySpecsRoundTrip) {
  EXPECT_EQ(array_spec({3, 0, 1, 2, 7, 5, 5, 8}), "0-3,5,7-8");
  EXPECT_EQ(array_spec({4}), "4");
  EXPECT_EQ(parse_array_spec("0-3,5,7-8"), (std::vector<int>{0, 1, 2, 3, 5, 7, 8}));
  EXPECT_EQ(parse_array_spec("[1-3%2]"), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(parse_array_spec("0-6:3"), (std::vector<int>{0, 3, 6}));
  for (const char* bad : {"", "a", "3-1", "1-2-3", "1:0"})
    EXPECT_THROW(parse_array_spec(bad), UsageError) << bad;
}

TEST(Slurm, ScriptRunsEachCellThroughGridCell) {
  ScriptInputs in;
  in.exe = "/opt/finerl/bin/finerl";
  in.plan_path = "/home/me/plans/my plan.yaml";
  in.out_dir = "/shared/runs/p";
  in.plan_name = "p";
  in.scale = 0.1;
  in.cells = {0, 1, 2, 5};
  in.log_dir = "/shared/runs/p/.grid/slurm";
  in.command = "finerl grid --plan x --backend slurm";
  Options o;
  o.partition = "cpu";
  o.time = "12:00:00";
  o.mem = "4G";
  o.cpus_per_task = 2;
  o.max_parallel = 10;
  o.requeue = true;
  o.sbatch_args = {"--account=proj"};
  const std::string s = sbatch_script(in, o);
  for (const char* line :
       {"#!/bin/bash\n", "#SBATCH --job-name=finerl-p\n", "#SBATCH --array=0-2,5%10\n",
        "#SBATCH --cpus-per-task=2\n", "#SBATCH --output=/shared/runs/p/.grid/slurm/%A_%a.out\n",
        "#SBATCH --open-mode=append\n", "#SBATCH --signal=B:USR1@300\n", "#SBATCH --requeue\n",
        "#SBATCH --time=12:00:00\n", "#SBATCH --partition=cpu\n", "#SBATCH --mem=4G\n",
        "#SBATCH --account=proj\n", "requeue=1\n",
        "/opt/finerl/bin/finerl grid --plan '/home/me/plans/my plan.yaml' --out /shared/runs/p --cell "
        "\"$cell\" "
        "--threads 2 --scale 0.1 &\n",
        "trap 'warned=1; kill -USR1 \"$pid\" 2>/dev/null' USR1\n",
        "scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${cell}\"\n", "exit \"$rc\"\n"})
    EXPECT_NE(s.find(line), std::string::npos) << line << "\n" << s;
  // Every #SBATCH line comes before the first command (sbatch stops reading them there).
  EXPECT_LT(s.rfind("#SBATCH"), s.find("set -u"));
  Options plain;
  const std::string p = sbatch_script(in, plain);
  EXPECT_NE(p.find("#SBATCH --no-requeue\n"), std::string::npos);
  EXPECT_NE(p.find("#SBATCH --array=0-2,5\n"), std::string::npos);
  EXPECT_EQ(p.find("--partition"), std::string::npos);
  EXPECT_EQ(p.find("#SBATCH --time"), std::string::npos);
}

TEST(Slurm, RecordRoundTrip) {
  const fs::path dir = fs::temp_directory_path() / ("finerl_test_slurm_record_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / ".grid");
  EXPECT_FALSE(load_record(dir.string()).has_value());
  Record r;
  r.plan_path = "/p.yaml";
  r.scale = 0.5;
  r.options.time = "1:00:00";
  r.options.max_parallel = 3;
  r.options.cpus_per_task = 2;
  r.options.requeue = true;
  r.options.sbatch_args = {"--qos=long"};
  r.submissions.push_back({"100", "0-3", "/s1", "2026-01-01T00:00:00", {0, 1, 2, 3}});
  r.submissions.push_back({"107", "1", "/s2", "2026-01-01T01:00:00", {1}});
  save_record(dir.string(), r);
  const auto back = load_record(dir.string());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->plan_path, "/p.yaml");
  EXPECT_EQ(back->scale, 0.5);
  EXPECT_EQ(back->options.time, std::optional<std::string>("1:00:00"));
  EXPECT_FALSE(back->options.partition.has_value());
  EXPECT_EQ(back->options.max_parallel, std::optional<int>(3));
  EXPECT_EQ(back->options.cpus_per_task, 2);
  EXPECT_TRUE(back->options.requeue);
  EXPECT_EQ(back->options.sbatch_args, std::vector<std::string>{"--qos=long"});
  ASSERT_EQ(back->submissions.size(), 2u);
  EXPECT_EQ(back->submissions[1].cells, std::vector<int>{1});
  const auto latest = latest_task_of_cells(*back);
  EXPECT_EQ(latest.at(0), "100_0");
  EXPECT_EQ(latest.at(1), "107_1");  // the resubmission
  EXPECT_EQ(latest.at(3), "100_3");
  std::ofstream(record_path(dir.string())) << "{not json";
  EXPECT_THROW(load_record(dir.string()), IoError);
  fs::remove_all(dir);
}

TEST(Slurm, ParsesSqueueAndSacct) {
  const auto q =
      parse_squeue("12_0|RUNNING|None\n12_[2-3%1]|PENDING|JobArrayTaskLimit\n12_1|COMPLETED|None\n\n");
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q.at("12_0").state, "RUNNING");
  EXPECT_EQ(q.at("12_0").reason, "");
  EXPECT_EQ(q.at("12_3").state, "PENDING");
  EXPECT_EQ(q.at("12_3").reason, "JobArrayTaskLimit");
  const auto s =
      parse_sacct("12_0|CANCELLED by 0|0:15\n12_1|OUT_OF_MEMORY|0:125\n12_1.batch|x|y\n13|COMPLETED|0:0\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.at("12_0").state, "CANCELLED by 0");
  EXPECT_EQ(s.at("12_1").exit_code, "0:125");
  EXPECT_TRUE(is_queued("PENDING"));
  EXPECT_TRUE(is_queued("REQUEUED"));
  EXPECT_FALSE(is_queued("RUNNING"));
  EXPECT_TRUE(is_running("COMPLETING"));
  EXPECT_FALSE(is_running("CANCELLED by 0"));
}

TEST(Slurm, CellStates) {
  RunStatus none;
  EXPECT_EQ(classify_cell(none, false, nullptr).state, "new");
  const TaskState pending{"PENDING", "Resources", "", "squeue"};
  const auto p = classify_cell(none, false, &pending);
  EXPECT_EQ(p.state, "pending");
  EXPECT_EQ(p.reason, "Resources");
  RunStatus running{true, true, "running", "", "", 1000, 4000};
  const TaskState r{"RUNNING", "", "", "squeue"};
  EXPECT_EQ(classify_cell(running, false, &r).state, "running");
  EXPECT_EQ(classify_cell(running, true, nullptr).state, "running");  // local: the lock says so
  // Killed without a clean stop (no lock, no live task): resumable.
  const auto killed = classify_cell(running, false, nullptr);
  EXPECT_EQ(killed.state, "stopped");
  EXPECT_NE(killed.reason.find("last checkpoint at env step 1000"), std::string::npos) << killed.reason;
  RunStatus interrupted{true, true, "interrupted", "", "SIGTERM", 1500, 4000};
  const TaskState cancelled{"CANCELLED by 0", "", "0:15", "sacct"};
  const auto c = classify_cell(interrupted, false, &cancelled);
  EXPECT_EQ(c.state, "stopped");
  EXPECT_EQ(c.reason,
            "Slurm: CANCELLED by 0 (exit 0:15); stopped by SIGTERM at env step 1500 with a checkpoint");
  const TaskState timeout{"TIMEOUT", "", "0:0", "sacct"};
  EXPECT_EQ(classify_cell(interrupted, false, &timeout).state, "stopped");
  const TaskState oom{"OUT_OF_MEMORY", "", "0:125", "sacct"};
  const auto o = classify_cell(running, false, &oom);
  EXPECT_EQ(o.state, "failed");
  EXPECT_NE(o.reason.find("OUT_OF_MEMORY"), std::string::npos) << o.reason;
  EXPECT_NE(o.reason.find("resumes it from its checkpoint"), std::string::npos) << o.reason;
  RunStatus failed{true, true, "failed", "training diverged at env step 7", "", 7, 4000};
  const auto f = classify_cell(failed, false, nullptr);
  EXPECT_EQ(f.state, "failed");
  EXPECT_NE(f.reason.find("training diverged"), std::string::npos) << f.reason;
  RunStatus finished{true, true, "finished", "", "", 4000, 4000};
  const TaskState completing{"COMPLETING", "", "", "squeue"};
  EXPECT_EQ(classify_cell(finished, false, &completing).state, "done");
}

TEST(Slurm, RunCommandCapturesOutputAndMissingPrograms) {
  const CommandResult ok = run_command({"sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_EQ(ok.rc, 3);
  EXPECT_EQ(ok.out, "out\nerr\n");
  const CommandResult missing = run_command({"finerl-no-such-program"});
  EXPECT_TRUE(missing.missing);
  EXPECT_EQ(missing.rc, 127);
}

}  // namespace
}  // namespace finerl::slurm
