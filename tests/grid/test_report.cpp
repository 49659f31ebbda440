// Report on synthetic run folders with known values: grouping, resampling, means, stds, AULC, tables,
// figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "finerl/core/error.hpp"
#include "finerl/train/report.hpp"

namespace fs = std::filesystem;

namespace finerl {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Row {
  double step, ret, smooth = kNaN, hf = kNaN, success = kNaN;
};

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("finerl_test_report_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// A run folder as the trainer writes it (config.yaml, metrics.csv in the contract's column order,
// status.json).
void make_run(const fs::path& dir, const std::string& algo, const std::string& env, int d, int seed,
              const std::vector<Row>& rows, const std::string& extra_yaml = "",
              const std::string& state = "finished", double dt = 0.05) {
  fs::create_directories(dir);
  std::ofstream(dir / "config.yaml") << "run:\n  algo: " << algo << "\n  env: " << env << "\n  seed: " << seed
                                     << "\n  out: " << dir.string()
                                     << "\n  preset: \"\"\nenv:\n  time_divisor: " << d
                                     << "\ntrain:\n  steps: 300\n  threads: " << (seed + 1)
                                     << "\n  log_every_s: " << 30 * (seed + 1)
                                     << "\n  checkpoint_every: " << 100 * (seed + 1) << "\n"
                                     << extra_yaml;
  std::ofstream m(dir / "metrics.csv");
  m << "env_step,physical_time,episodes,updates,eval_return_mean,eval_return_std,eval_length_mean,"
       "eval_success_rate,action_smoothness,action_hf_share,train_return_mean,actor_loss,steps_per_s,wall_"
       "time_s\n";
  for (const auto& r : rows)
    m << num(r.step) << "," << num(r.step * dt / d) << ",1,2," << num(r.ret) << ",1.5,200," << num(r.success)
      << "," << num(r.smooth) << "," << num(r.hf) << ",nan,0.25,1000," << num(r.step / 1000) << "\n";
  std::ofstream(dir / "status.json") << "{\"state\": \"" << state
                                     << "\", \"env_step\": 300, \"total_steps\": 300}";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const GroupResult& find(const std::vector<GroupResult>& gs, const std::string& label,
                        const std::string& task) {
  for (const auto& g : gs)
    if (g.label() == label && g.task() == task) return g;
  throw std::runtime_error("no group " + label + " / " + task);
}

TEST(Report, ResampleAndAulcClosedForms) {
  // Evaluations land on ceil(step / delta) * delta; the last one in a bucket wins; empty buckets are NaN.
  const auto c = resample({0, 150, 290, 310}, {1, 2, 3, 4}, 100, 5);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0], 1);
  EXPECT_TRUE(std::isnan(c[1]));
  EXPECT_EQ(c[2], 2);
  EXPECT_EQ(c[3], 3);
  EXPECT_EQ(c[4], 4);
  const auto same = resample({0, 100, 200, 250, 300}, {0, 1, 2, 9, 3}, 100, 4);  // 250 and 300 share bucket 3
  EXPECT_EQ(same, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(aulc({0, 10, 20, 30}), 15.0);    // (5 + 15 + 25) / 3
  EXPECT_DOUBLE_EQ(aulc({0, kNaN, 20, 30}), 25.0);  // only the pair (20, 30)
  EXPECT_DOUBLE_EQ(aulc({7}), 7.0);                 // one evaluation
  EXPECT_TRUE(std::isnan(aulc({kNaN, kNaN})));
  const Stat s = stat_of({30, 60, 3, kNaN});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 31.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(542.0));  // population std: ((1 + 841 + 784) / 3)^(1/2)
}

TEST(Report, SyntheticRunsGiveExactStatisticsAndTables) {
  const fs::path root = temp_dir("synthetic");
  // acer on Hopper d=1, three seeds, evaluations every 100 steps.
  make_run(root / "a0", "acer", "Hopper", 1, 0, {{0, 0, 0.5}, {100, 10}, {200, 20}, {300, 30, 0.1, 0.2}});
  make_run(root / "a1", "acer", "Hopper", 1, 1, {{0, 0}, {100, 20}, {200, 40}, {300, 60, 0.2, 0.4}});
  make_run(root / "a2", "acer", "Hopper", 1, 2, {{0, 3}, {100, 3}, {200, 3}, {300, 3, 0.3, 0.6}});
  // susacer with two values of susacer.e0: two variant groups. The e0=4 seed 1 run is unfinished (stops at
  // 200).
  const std::string e2 = "susacer:\n  e0: 2\n  b: 3\n", e4 = "susacer:\n  e0: 4\n  b: 3\n";
  make_run(root / "s20", "susacer", "Hopper", 1, 0,
           {{0, 5}, {100, 50}, {200, 100}, {300, 100, 0.01, 0.05, 1.0}}, e2);
  make_run(root / "s40", "susacer", "Hopper", 1, 0, {{0, 5}, {100, 15}, {200, 25}, {300, 35, 0.02, 0.1, 0.5}},
           e4);
  make_run(root / "s41", "susacer", "Hopper", 1, 1, {{0, 5}, {100, 25}, {200, 45}}, e4, "interrupted");
  // acer on Hopper d=2 (evaluations every 200 steps) and on Ant d=1.
  make_run(root / "nested" / "d2", "acer", "Hopper", 2, 0, {{0, 0}, {200, 40}, {400, 80}});
  make_run(root / "ant", "acer", "Ant", 1, 0, {{0, -10}, {100, 10}});

  const auto dirs = find_runs({root.string()});
  ASSERT_EQ(dirs.size(), 8u);
  std::vector<RunData> runs;
  for (const auto& d : dirs) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 5u);

  const GroupResult& acer = find(groups, "acer", "Hopper-d1");
  EXPECT_EQ(acer.run_dirs.size(),
            3u);  // threads, out, logging, checkpoints differ between seeds: not variants
  EXPECT_EQ(acer.finished, 3);
  EXPECT_EQ(acer.delta, 100.0);
  EXPECT_DOUBLE_EQ(acer.dt, 0.05);
  EXPECT_EQ(acer.steps, (std::vector<double>{0, 100, 200, 300}));
  EXPECT_DOUBLE_EQ(acer.curve_mean[1], 11.0);  // (10 + 20 + 3) / 3
  EXPECT_DOUBLE_EQ(acer.curve_std[1], std::sqrt((1.0 + 81.0 + 64.0) / 3.0));
  EXPECT_DOUBLE_EQ(acer.final_return.mean, 31.0);
  EXPECT_DOUBLE_EQ(acer.final_return.std, std::sqrt(542.0));
  EXPECT_DOUBLE_EQ(acer.aulc.mean, 16.0);  // per seed 15, 30, 3
  EXPECT_DOUBLE_EQ(acer.aulc.std, std::sqrt(122.0));
  EXPECT_NEAR(acer.smoothness.mean, 0.2, 1e-12);  // final-evaluation values 0.1, 0.2, 0.3
  EXPECT_NEAR(acer.hf_share.mean, 0.4, 1e-12);
  EXPECT_EQ(acer.success.n, 0);

  const GroupResult& s2 = find(groups, "susacer (e0=2)", "Hopper-d1");
  EXPECT_DOUBLE_EQ(s2.final_return.mean, 100.0);
  EXPECT_DOUBLE_EQ(s2.final_return.std, 0.0);
  EXPECT_DOUBLE_EQ(s2.aulc.mean, (27.5 + 75.0 + 100.0) / 3.0);
  EXPECT_DOUBLE_EQ(s2.success.mean, 1.0);
  const GroupResult& s4 = find(groups, "susacer (e0=4)", "Hopper-d1");
  EXPECT_EQ(s4.run_dirs.size(), 2u);
  EXPECT_EQ(s4.finished, 1);
  EXPECT_EQ(s4.final_return.n, 1);  // the unfinished run lacks the last grid point
  EXPECT_DOUBLE_EQ(s4.final_return.mean, 35.0);
  EXPECT_EQ(s4.curve_n, (std::vector<int>{2, 2, 2, 1}));
  EXPECT_DOUBLE_EQ(s4.aulc.mean, (20.0 + 25.0) / 2.0);  // seed 0: (10+20+30)/3; seed 1: (15+35)/2
  EXPECT_DOUBLE_EQ(s4.aulc.std, 2.5);

  const GroupResult& d2 = find(groups, "acer", "Hopper-d2");
  EXPECT_EQ(d2.delta, 200.0);
  EXPECT_DOUBLE_EQ(d2.dt, 0.025);
  EXPECT_DOUBLE_EQ(d2.aulc.mean, 40.0);

  const fs::path out = root / "report";
  ReportOptions opt;
  opt.out_dir = out.string();
  opt.plots = std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
  const ReportFiles files = write_report(groups, opt);
  for (const char* f :
       {"report.md", "results.csv", "curves.json", "plot.py", "tables/final.md", "tables/aulc.md",
        "tables/final.csv", "tables/aulc.csv", "tables/Hopper-d1.md", "tables/Ant-d1.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string final_md = slurp(out / "tables" / "final.md");
  EXPECT_NE(final_md.find("| Algorithm | Ant-d1 | Hopper-d1 | Hopper-d2 |"), std::string::npos) << final_md;
  // A single run shows its value without "± 0.0", marked n=1; a column with one group has no bold.
  EXPECT_NE(final_md.find("| acer | 10.0 (n=1) | 31.0 ± 23.3 | 80.0 (n=1) |"), std::string::npos) << final_md;
  EXPECT_NE(final_md.find("| susacer (e0=2) |  | **100.0** (n=1) |  |"), std::string::npos) << final_md;
  EXPECT_EQ(final_md.find("± 0.0 "), std::string::npos) << final_md;
  const std::string task = slurp(out / "tables" / "Hopper-d1.md");
  EXPECT_NE(task.find("| Seeds (finished) | Final step |"), std::string::npos) << task;
  // Lowest action change and HF share are best; the susacer e0=2 run has both. One seed: the seed column says
  // so, the cells show the value alone.
  EXPECT_NE(
      task.find(
          "| susacer (e0=2) | **100.0** | **67.5** | **0.0100** | **0.050** | **1.00** | 1 (1) | 300 |"),
      std::string::npos)
      << task;
  // Two seeds, one finished: the final-step cells come from one run and say so.
  EXPECT_NE(task.find("| susacer (e0=4) | 35.0 (n=1) | 22.5 ± 2.5 |"), std::string::npos) << task;
  const std::string task_d2 = slurp(out / "tables" / "Hopper-d2.md");  // one group: nothing to compare
  EXPECT_EQ(task_d2.find("**"), std::string::npos) << task_d2;
  EXPECT_NE(task_d2.find("| acer | 80.0 | 40.0 |"), std::string::npos) << task_d2;
  const std::string csv = slurp(out / "results.csv");
  EXPECT_NE(csv.find("Hopper,1,acer,\"\",3,3,300,31,23.28089345,3,16,11.04536102,0.2,"), std::string::npos)
      << csv;
  if (opt.plots) {
    EXPECT_TRUE(files.plot_error.empty()) << files.plot_error;
    for (const char* png :
         {"curves/Hopper-d1.png", "curves/Hopper-d2.png", "curves/Ant-d1.png", "curves/Hopper-all-d.png"}) {
      ASSERT_TRUE(fs::exists(out / png)) << png;
      EXPECT_GT(fs::file_size(out / png), 10000u) << png;
      EXPECT_EQ(slurp(out / png).substr(1, 3), "PNG");
    }
    EXPECT_NE(slurp(out / "report.md").find("![Hopper-d1](curves/Hopper-d1.png)"), std::string::npos);
  }
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// The cost of each run: env steps and wall/CPU time from status.json (the trainer's totals over all sessions);
// a run of a build that did not record them takes its wall time from the last metrics row and has no CPU time,
// which the total says.
TEST(Report, CostTableListsEveryRunAndTheTotals) {
  const fs::path root = temp_dir("cost");
  const std::vector<Row> rows{{0, 0}, {100, 10}, {300, 20}};
  make_run(root / "a0", "acer", "Hopper", 1, 0, rows);
  std::ofstream(root / "a0" / "status.json")
      << R"({"state": "finished", "env_step": 720000, "total_steps": 720000, "wall_time_s": 7200, )"
      << R"("cpu_time_s": 3600})";
  make_run(root / "a1", "acer", "Hopper", 1, 1, rows, "", "interrupted");  // no times in status.json
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 1u);
  ASSERT_EQ(groups[0].costs.size(), 2u);
  const fs::path out = root / "report";
  ReportOptions opt;
  opt.out_dir = out.string();
  opt.plots = false;
  write_report(groups, opt);
  const std::string md = slurp(out / "tables" / "cost.md");
  EXPECT_NE(md.find("| Hopper-d1 | acer | 0 | finished | 720000 | 2.00 | 1.00 | 100 |"), std::string::npos)
      << md;
  // Seed 1: 300 steps (status.json) in 0.3 s (the last row's wall_time_s = step / 1000), CPU time unknown.
  EXPECT_NE(md.find("| Hopper-d1 | acer | 1 | interrupted | 300 | 0.00 | – | 1000 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| **total** | 2 runs | | | 720300 | 2.00 | 1.00 (1 runs without CPU time) | |"),
            std::string::npos)
      << md;
  const std::string csv = slurp(out / "tables" / "cost.csv");
  EXPECT_NE(csv.find("Hopper,1,acer,\"\",0,finished,720000,7200,3600,100,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("Hopper,1,acer,\"\",1,interrupted,300,0.3,,1000,"), std::string::npos) << csv;
  EXPECT_NE(
      slurp(out / "report.md").find("## Cost\n\n2 runs, 720300 env steps, 2.00 wall hours, 1.00 CPU hours"),
      std::string::npos);
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// Variants that differ in many keys (a preset moves ten of them) are labelled by the fewest keys that tell the
// groups apart; a figure of one algorithm puts the algorithm in its title and the variants in the legend.
TEST(Report, LabelsNameOnlyTheKeysThatTellGroupsApart) {
  const fs::path root = temp_dir("labels");
  std::string many_a, many_b;
  for (const char* k : {"actor_lr", "critic_lr", "alpha", "n", "batch_size", "memory_size", "learning_starts",
                        "actor_hidden", "critic_hidden", "gamma"}) {
    many_a += std::string("  ") + k + ": 1\n";
    many_b += std::string("  ") + k + ": 2\n";
  }
  const std::vector<Row> rows{{0, 0}, {100, 10}, {200, 20}};
  for (int seed : {0, 1}) {
    make_run(root / ("default" + std::to_string(seed)), "acerac", "Pendulum", 1, seed, rows,
             "acerac:\n" + many_a);
    make_run(root / ("preset" + std::to_string(seed)), "acerac", "Pendulum", 1, seed, rows,
             "acerac:\n" + many_b);
    // The preset runs name their preset.
    const fs::path cfg = root / ("preset" + std::to_string(seed)) / "config.yaml";
    std::string text = slurp(cfg);
    const std::string no_preset = "preset: \"\"";
    text.replace(text.find(no_preset), no_preset.size(), "preset: acerac/pendulum");
    std::ofstream(cfg) << text;
  }
  // A 2 x 2 sweep of two keys that also moves a third in step with the first.
  for (const char* e0 : {"2", "4"})
    for (const char* te : {"3e4", "1e5"})
      make_run(root / (std::string("s") + e0 + te), "susacer", "Hopper", 1, 0, rows,
               std::string("susacer:\n  e0: ") + e0 + "\n  t_e: " + te + "\n  e0_copy: " + e0 + "\n");
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 6u);
  const GroupResult& def = find(groups, "acerac (preset=\"\")", "Pendulum-d1");
  EXPECT_EQ(def.run_dirs.size(), 2u);
  const GroupResult& pre = find(groups, "acerac (preset=acerac/pendulum)", "Pendulum-d1");
  EXPECT_NE(pre.config_diff.find("actor_lr=2"), std::string::npos) << pre.config_diff;  // all keys kept here
  EXPECT_NE(pre.config_diff.find("gamma=2"), std::string::npos) << pre.config_diff;
  const GroupResult& sw = find(groups, "susacer (e0=4, t_e=3e4)", "Hopper-d1");
  EXPECT_EQ(sw.config_diff, "e0=4, e0_copy=4, t_e=3e4");
  for (const auto& g : groups) EXPECT_LE(g.label().size(), 40u) << g.label();

  const fs::path out = root / "report";
  ReportOptions opt;
  opt.out_dir = out.string();
  opt.plots = false;
  write_report(groups, opt);
  const auto cj = nlohmann::json::parse(slurp(out / "curves.json"));
  ASSERT_EQ(cj["tasks"].size(), 2u);
  const auto& hopper = cj["tasks"][0];
  EXPECT_EQ(hopper["title"], "Hopper, time divisor d = 1, susacer (mean ± 1 std over seeds)");
  std::vector<std::string> legend;
  for (const auto& g : hopper["groups"]) legend.push_back(g["label"]);
  EXPECT_EQ(legend,
            (std::vector<std::string>{"e0=2, t_e=1e5", "e0=2, t_e=3e4", "e0=4, t_e=1e5", "e0=4, t_e=3e4"}));
  EXPECT_NE(slurp(out / "results.csv").find(",\"e0=4, e0_copy=4, t_e=3e4\"\n"), std::string::npos);
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// A plan of one-at-a-time changes (a base and variants that each move one key): each group is labelled by its own
// change, the base by the algorithm alone, also when the variants change different keys.
TEST(Report, OneAtATimeVariantsAreLabelledByTheirChange) {
  const fs::path root = temp_dir("one_at_a_time");
  const std::vector<Row> rows{{0, 0}, {100, 10}, {200, 20}};
  const std::string base = "acerac:\n  std: 0.4\n  actor_lr: 1.0e-5\n  normalize_obs: false\n";
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"base", base},
      {"std", "acerac:\n  std: 0.3\n  actor_lr: 1.0e-5\n  normalize_obs: false\n"},
      {"lr_hi", "acerac:\n  std: 0.4\n  actor_lr: 1.0e-4\n  normalize_obs: false\n"},
      {"lr_mid", "acerac:\n  std: 0.4\n  actor_lr: 3.0e-5\n  normalize_obs: false\n"},
      {"norm", "acerac:\n  std: 0.4\n  actor_lr: 1.0e-5\n  normalize_obs: true\n"}};
  for (const auto& [name, yaml] : variants)
    for (int seed : {0, 1})
      make_run(root / (name + std::to_string(seed)), "acerac", "Hopper", 1, seed, rows, yaml);
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 5u);
  std::vector<std::string> labels;
  for (const auto& g : groups) {
    labels.push_back(g.label());
    EXPECT_EQ(g.run_dirs.size(), 2u) << g.label();
  }
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(labels,
            (std::vector<std::string>{"acerac", "acerac (actor_lr=1.0e-4)", "acerac (actor_lr=3.0e-5)",
                                      "acerac (normalize_obs=true)", "acerac (std=0.3)"}));
  const GroupResult& norm = find(groups, "acerac (normalize_obs=true)", "Hopper-d1");
  EXPECT_NE(norm.config_diff.find("std=0.4"), std::string::npos) << norm.config_diff;  // all keys kept here
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// A task with only some of the variants (a grid still running) labels them as the tasks that have all: the
// labels are chosen over every task of the algorithm, so a table row is one configuration.
TEST(Report, VariantLabelsAreTheSameOnEveryTask) {
  const fs::path root = temp_dir("labels_across_tasks");
  const std::vector<Row> rows{{0, 0}, {100, 10}, {200, 20}};
  const std::string base = "acerac:\n  std: 0.4\n  normalize_obs: false\n";
  const std::string std03 = "acerac:\n  std: 0.3\n  normalize_obs: false\n";
  const std::string norm = "acerac:\n  std: 0.4\n  normalize_obs: true\n";
  make_run(root / "hc_base", "acerac", "HalfCheetah", 1, 0, rows, base);
  make_run(root / "hc_std", "acerac", "HalfCheetah", 1, 0, rows, std03);
  make_run(root / "hc_norm", "acerac", "HalfCheetah", 1, 0, rows, norm);
  make_run(root / "w_base", "acerac", "Walker2d", 1, 0, rows, base);  // Walker2d: two of the three only
  make_run(root / "w_std", "acerac", "Walker2d", 1, 0, rows, std03);
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 5u);
  for (const char* task : {"HalfCheetah-d1", "Walker2d-d1"}) {
    EXPECT_EQ(find(groups, "acerac", task).run_dirs.size(), 1u) << task;
    EXPECT_EQ(find(groups, "acerac (std=0.3)", task).run_dirs.size(), 1u) << task;
  }
  EXPECT_EQ(find(groups, "acerac (normalize_obs=true)", "HalfCheetah-d1").run_dirs.size(), 1u);
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

void set_preset(const fs::path& run, const std::string& preset) {
  const fs::path cfg = run / "config.yaml";
  std::string text = slurp(cfg);
  const std::string no_preset = "preset: \"\"";
  text.replace(text.find(no_preset), no_preset.size(), "preset: " + preset);
  std::ofstream(cfg) << text;
}

// Runs a grid made (folders "<env>-d<d>-<algo>[-<variant>]-s<seed>") are labelled by the plan's variant names, the
// same at every d, and a differing run.preset alone does not split a group; a name that stands for two
// configurations, or a folder that does not match its config, falls back to the labels from the keys.
TEST(Report, GridRunsAreLabelledByTheirPlanVariant) {
  const fs::path root = temp_dir("plan_variants");
  const std::vector<Row> rows{{0, 0}, {100, 10}, {200, 20}};
  const std::string mujoco = "acerac:\n  std: 0.4\n  reward_scale: 0.1\n";
  const std::string tnnls = "acerac:\n  std: 0.4\n  reward_scale: 1\n";
  make_run(root / "Hopper-d1-acerac-mujoco-s0", "acerac", "Hopper", 1, 0, rows, mujoco);
  // Seed 1 was made by a later build that records a key added since (at its default).
  make_run(root / "Hopper-d1-acerac-mujoco-s1", "acerac", "Hopper", 1, 1, rows, mujoco + "  new_key: 1\n");
  set_preset(root / "Hopper-d1-acerac-mujoco-s0", "acerac/mujoco");  // a copied cell: other preset, same keys
  set_preset(root / "Hopper-d1-acerac-mujoco-s1", "acerac/tnnls");
  make_run(root / "Hopper-d1-acerac-tnnls-s0", "acerac", "Hopper", 1, 0, rows, tnnls);
  make_run(root / "Hopper-d1-sac-s0", "sac", "Hopper", 1, 0, rows);
  // At d = 10 only one variant has run so far: the keys alone would label it "acerac".
  make_run(root / "Hopper-d10-acerac-mujoco-s0", "acerac", "Hopper", 10, 0, rows, mujoco);
  // One name, two configurations: labelled from the keys.
  make_run(root / "Walker2d-d1-susacer-x-s0", "susacer", "Walker2d", 1, 0, rows, "susacer:\n  e0: 2\n");
  make_run(root / "Walker2d-d1-susacer-x-s1", "susacer", "Walker2d", 1, 1, rows, "susacer:\n  e0: 4\n");
  // A folder whose name says seed 1 for a seed-0 run is not a grid cell.
  make_run(root / "Walker2d-d1-ppo-a-s1", "ppo", "Walker2d", 1, 0, rows, "ppo:\n  lr: 1\n");
  make_run(root / "Walker2d-d1-ppo-b-s1", "ppo", "Walker2d", 1, 1, rows, "ppo:\n  lr: 2\n");
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  std::vector<std::string> labels;
  for (const auto& g : groups) labels.push_back(g.label() + " @ " + g.task());
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(labels, (std::vector<std::string>{
                        "acerac (mujoco) @ Hopper-d1", "acerac (mujoco) @ Hopper-d10",
                        "acerac (tnnls) @ Hopper-d1", "ppo (lr=1) @ Walker2d-d1", "ppo (lr=2) @ Walker2d-d1",
                        "sac @ Hopper-d1", "susacer (e0=2) @ Walker2d-d1", "susacer (e0=4) @ Walker2d-d1"}));
  const GroupResult& m = find(groups, "acerac (mujoco)", "Hopper-d1");
  EXPECT_EQ(m.run_dirs.size(), 2u);
  EXPECT_NE(m.config_diff.find("reward_scale=0.1"), std::string::npos) << m.config_diff;
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// The figures' legend sits below the axes (covering no curve) and inside the saved image, also with many long
// labels. plot.py --layout reports where matplotlib put everything.
TEST(Report, LegendsStayOutOfTheAxesAndInsideTheFigure) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no python3-matplotlib";
  const fs::path root = temp_dir("legend");
  for (int v = 0; v < 8; ++v)
    for (int d : {1, 2}) {
      // Two independent keys: both are needed to tell the 8 variants apart, so the labels are long.
      const std::string extra = "acerac:\n  a_rather_long_hyperparameter_name: " + std::to_string(v / 2) +
                                "\n  another_long_key_to_make_labels_long: " + std::to_string(v % 2) + "\n";
      std::string name = "v";  // (not "v" + std::to_string(v): a GCC 12 -Wrestrict false positive)
      name += std::to_string(v) + "d" + std::to_string(d);
      make_run(root / name, "acerac", "Hopper", d, 0, {{0, 0}, {100, 10.0 * v}, {200, 20.0 * v}}, extra);
    }
  make_run(root / "sac", "sac", "Hopper", 1, 0, {{0, 0}, {100, 5}, {200, 7}});
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  const fs::path out = root / "report";
  ReportOptions opt;
  opt.out_dir = out.string();
  const ReportFiles files = write_report(groups, opt);
  ASSERT_TRUE(files.plot_error.empty()) << files.plot_error;
  const std::string cmd = "/usr/bin/python3 " + (out / "plot.py").string() + " " +
                          (out / "curves.json").string() + " --layout " + (out / "layout.json").string() +
                          " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto layout = nlohmann::json::parse(slurp(out / "layout.json"));
  ASSERT_EQ(layout.size(), 4u);  // Hopper-d1, Hopper-d2, Hopper-all-d, Hopper-vs-d
  auto overlap = [](const nlohmann::json& a, const nlohmann::json& b) {
    return a[0].get<double>() < b[2].get<double>() && b[0].get<double>() < a[2].get<double>() &&
           a[1].get<double>() < b[3].get<double>() && b[1].get<double>() < a[3].get<double>();
  };
  for (const auto& [file, fig] : layout.items()) {
    SCOPED_TRACE(file);
    ASSERT_FALSE(fig["legend"].is_null());
    const auto& leg = fig["legend"];
    for (const auto& ax : fig["axes"]) EXPECT_FALSE(overlap(leg, ax)) << leg << " vs axes " << ax;
    const auto& f = fig["figure"];
    for (int i : {0, 1}) EXPECT_GE(leg[i].get<double>(), f[i].get<double>() - 0.5) << leg << " in " << f;
    for (int i : {2, 3}) EXPECT_LE(leg[i].get<double>(), f[i].get<double>() + 0.5) << leg << " in " << f;
  }
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// Envs run at two or more divisors get the final return and AULC against d: one line per group label, a
// point per divisor the group has (a group at one d is a single point), missing values null, not 0; and a
// table of "final / AULC" cells. A report of one d has neither.
TEST(Report, FinalAndAulcAgainstTheTimeDivisor) {
  const fs::path root = temp_dir("vs_d");
  // acer at d = 1: finals 30, 60, AULCs 15, 30; at d = 3: finals 12, 24, AULCs 6, 12.
  make_run(root / "acer1_0", "acer", "Pendulum", 1, 0, {{0, 0}, {100, 10}, {200, 20}, {300, 30}});
  make_run(root / "acer1_1", "acer", "Pendulum", 1, 1, {{0, 0}, {100, 20}, {200, 40}, {300, 60}});
  make_run(root / "acer3_0", "acer", "Pendulum", 3, 0, {{0, 0}, {100, 4}, {200, 8}, {300, 12}});
  make_run(root / "acer3_1", "acer", "Pendulum", 3, 1, {{0, 0}, {100, 8}, {200, 16}, {300, 24}});
  // sac: one seed per d; at d = 3 its last evaluation has no return (no final value), AULC (5 + 15) / 2.
  make_run(root / "sac1", "sac", "Pendulum", 1, 0, {{0, 10}, {100, 30}, {200, 50}, {300, 70}});
  make_run(root / "sac3", "sac", "Pendulum", 3, 0, {{0, 0}, {100, 10}, {200, 20}, {300, kNaN}});
  // ppo at d = 1 only: final 100, AULC 50. Ant is run at one d: no figure of its own.
  make_run(root / "ppo1", "ppo", "Pendulum", 1, 0, {{0, 0}, {100, 100}});
  make_run(root / "ant", "acer", "Ant", 1, 0, {{0, -10}, {100, 10}});
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 6u);
  const fs::path out = root / "report";
  ReportOptions opt;
  opt.out_dir = out.string();
  opt.plots = std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
  const ReportFiles files = write_report(groups, opt);

  const auto cj = nlohmann::json::parse(slurp(out / "curves.json"));
  ASSERT_TRUE(cj.contains("vs_d"));
  ASSERT_EQ(cj["vs_d"].size(), 1u);  // Pendulum only
  const auto& v = cj["vs_d"][0];
  EXPECT_EQ(v["file"], "curves/Pendulum-vs-d.png");
  EXPECT_EQ(v["title"], "Pendulum: final return and AULC against the time divisor d (mean ± 1 std)");
  ASSERT_EQ(v["groups"].size(), 3u);
  const auto& acer = v["groups"][0];
  EXPECT_EQ(acer["label"], "acer");
  EXPECT_EQ(acer["d"], nlohmann::json({1, 3}));
  EXPECT_EQ(acer["runs"], nlohmann::json({2, 2}));
  EXPECT_EQ(acer["final_mean"], nlohmann::json({45.0, 18.0}));
  EXPECT_EQ(acer["final_std"], nlohmann::json({15.0, 6.0}));
  EXPECT_EQ(acer["final_n"], nlohmann::json({2, 2}));
  EXPECT_EQ(acer["aulc_mean"], nlohmann::json({22.5, 9.0}));
  EXPECT_EQ(acer["aulc_std"], nlohmann::json({7.5, 3.0}));
  EXPECT_EQ(acer["aulc_n"], nlohmann::json({2, 2}));
  const auto& ppo = v["groups"][1];
  EXPECT_EQ(ppo["label"], "ppo");
  EXPECT_EQ(ppo["d"], nlohmann::json({1}));  // a single point
  EXPECT_EQ(ppo["final_mean"], nlohmann::json({100.0}));
  EXPECT_EQ(ppo["aulc_mean"], nlohmann::json({50.0}));
  const auto& sac = v["groups"][2];
  EXPECT_EQ(sac["label"], "sac");
  EXPECT_EQ(sac["d"], nlohmann::json({1, 3}));
  EXPECT_EQ(sac["final_mean"], nlohmann::json({70.0, nullptr}));  // no final value at d = 3: null
  EXPECT_EQ(sac["final_std"], nlohmann::json({0.0, nullptr}));
  EXPECT_EQ(sac["final_n"], nlohmann::json({1, 0}));
  EXPECT_EQ(sac["aulc_mean"], nlohmann::json({40.0, 10.0}));
  EXPECT_EQ(sac["aulc_n"], nlohmann::json({1, 1}));

  // Bold per column and metric where two or more groups have it (d = 3 has one final value: none bold).
  const std::string table = slurp(out / "tables" / "Pendulum-vs-d.md");
  EXPECT_EQ(table,
            "| Algorithm | d=1 | d=3 |\n|---|---|---|\n"
            "| acer | 45.0 ± 15.0 / 22.5 ± 7.5 | 18.0 ± 6.0 / 9.0 ± 3.0 |\n"
            "| ppo | **100.0** (n=1) / **50.0** (n=1) |  |\n"
            "| sac | 70.0 (n=1) / 40.0 (n=1) | – / **10.0** (n=1) |\n");
  EXPECT_FALSE(fs::exists(out / "tables" / "Ant-vs-d.md"));
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("## Pendulum against the time divisor d\n"), std::string::npos) << md;
  EXPECT_NE(md.find("[tables/Pendulum-vs-d.md](tables/Pendulum-vs-d.md)\n\n" + table), std::string::npos)
      << md;
  EXPECT_EQ(md.find("Ant against"), std::string::npos) << md;
  if (opt.plots) {
    EXPECT_TRUE(files.plot_error.empty()) << files.plot_error;
    const std::string png = "curves/Pendulum-vs-d.png";
    ASSERT_TRUE(fs::exists(out / png));
    EXPECT_GT(fs::file_size(out / png), 10000u);
    EXPECT_EQ(slurp(out / png).substr(1, 3), "PNG");
    EXPECT_NE(std::find(files.pngs.begin(), files.pngs.end(), png), files.pngs.end());
    EXPECT_NE(md.find("![Pendulum against d](" + png + ")"), std::string::npos) << md;
    EXPECT_FALSE(fs::exists(out / "curves" / "Ant-vs-d.png"));
    // Written again where plotting fails: no figure of the previous report stays behind, listed or linked.
    ReportOptions failing = opt;
    failing.python = "/bin/false";
    const ReportFiles again = write_report(groups, failing);
    EXPECT_FALSE(again.plot_error.empty());
    const std::string md_again = slurp(out / "report.md");
    for (const std::string stale : {"curves/Pendulum-all-d.png", "curves/Pendulum-vs-d.png"}) {
      EXPECT_FALSE(fs::exists(out / stale)) << stale;
      EXPECT_EQ(std::find(again.pngs.begin(), again.pngs.end(), stale), again.pngs.end()) << stale;
      EXPECT_EQ(md_again.find(stale), std::string::npos) << stale;
    }
  }

  // Runs at one d only: no vs_d key, no table, no figure, no section.
  std::vector<RunData> d1;
  for (auto& r : runs)
    if (r.time_divisor == 1) d1.push_back(r);
  const fs::path out1 = root / "report_d1";
  opt.out_dir = out1.string();
  const ReportFiles files1 = write_report(analyse_runs(d1), opt);
  EXPECT_FALSE(nlohmann::json::parse(slurp(out1 / "curves.json")).contains("vs_d"));
  EXPECT_FALSE(fs::exists(out1 / "tables" / "Pendulum-vs-d.md"));
  EXPECT_FALSE(fs::exists(out1 / "curves" / "Pendulum-vs-d.png"));
  EXPECT_EQ(slurp(out1 / "report.md").find("against the time divisor"), std::string::npos);
  if (opt.plots) {
    EXPECT_TRUE(files1.plot_error.empty()) << files1.plot_error;
  }
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// --python must name an interpreter that exists; --out must not be (or lie inside) a run folder.
TEST(Report, OptionsAreCheckedBeforeAnythingIsWritten) {
  const fs::path root = temp_dir("options");
  make_run(root / "run", "acer", "Hopper", 1, 0, {{0, 0}, {100, 10}});
  const auto groups = analyse_runs({load_run((root / "run").string())});
  ReportOptions opt;
  opt.out_dir = (root / "report").string();
  opt.python = (root / "no" / "python3").string();
  try {
    write_report(groups, opt);
    FAIL() << "a missing interpreter was accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--python " + opt.python + ": no such file");
  }
  EXPECT_FALSE(fs::exists(root / "report"));
  opt.python = "finerl-no-such-python";
  EXPECT_THROW(check_report_options(opt), UsageError);
  opt.python = (root / "run" / "config.yaml").string();  // exists, not executable
  EXPECT_THROW(check_report_options(opt), UsageError);
  opt.python.clear();
  for (const fs::path& inside : {root / "run", root / "run" / "report", root / "run" / "a" / "b"}) {
    opt.out_dir = inside.string();
    try {
      check_report_options(opt);
      FAIL() << inside;
    } catch (const UsageError& e) {
      EXPECT_NE(
          std::string(e.what()).find((root / "run").string() + " is a run folder (it holds config.yaml)"),
          std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(root / "run" / "report"));
  // A folder that merely holds a config.yaml (no metrics, status or checkpoints) is not a run folder.
  fs::create_directories(root / "home");
  std::ofstream(root / "home" / "config.yaml") << "editor: vi\n";
  opt.out_dir = (root / "home" / "report").string();
  EXPECT_NO_THROW(check_report_options(opt));
  opt.out_dir = (root / "report").string();
  opt.python = "sh";  // a name on PATH
  EXPECT_NO_THROW(check_report_options(opt));
  fs::remove_all(root);
}

// A goal-task run folder: `steps` = train.steps; per row env_step, episodes, eval_success_rate, and, when the
// run is a hierarchy, srd_l0_ship_pos and dist_hist_00 .. dist_hist_17 (the given bins; the others 0, all
// NaN in a row with no bins before any training).
struct GoalRow {
  double step, episodes, success;
  double srd = kNaN;
  std::map<int, double> bins = {};  // empty: NaN bins
};
void make_goal_run(const fs::path& dir, const std::string& algo, const std::string& env, int seed,
                   const std::string& steps, const std::vector<GoalRow>& rows, bool hierarchy,
                   const std::string& state = "finished") {
  fs::create_directories(dir);
  std::ofstream(dir / "config.yaml") << "run:\n  algo: " << algo << "\n  env: " << env << "\n  seed: " << seed
                                     << "\n  out: " << dir.string()
                                     << "\n  preset: \"\"\nenv:\n  time_divisor: 1\ntrain:\n  steps: "
                                     << steps << "\n";
  std::ofstream m(dir / "metrics.csv");
  m << "env_step,physical_time,episodes,updates,eval_return_mean,eval_return_std,eval_length_mean,"
       "eval_success_rate,action_smoothness,action_hf_share,train_return_mean";
  if (hierarchy) {
    m << ",srd_l0_ship_pos,subgoal_success,subgoal_steps,subgoal_dist";
    for (int k = 0; k < kDistBins; ++k) m << "," << dist_bin_column(k);
  }
  m << ",steps_per_s,wall_time_s\n";
  for (const auto& r : rows) {
    m << num(r.step) << "," << num(r.step * 0.05) << "," << num(r.episodes) << ",0," << num(-r.step)
      << ",1,100," << num(r.success) << ",0.1,0.2,nan";
    if (hierarchy) {
      m << "," << num(r.srd) << ",0.5,10,0.3";
      for (int k = 0; k < kDistBins; ++k)
        m << "," << (r.bins.empty() ? "nan" : num(r.bins.count(k) ? r.bins.at(k) : 0.0));
    }
    m << ",1000,1\n";
  }
  std::ofstream(dir / "status.json") << "{\"state\": \"" << state << "\"}";
}

// Table 1 of the ASRD paper ("Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement
// Learning"): the mean success rate over the evaluations in the last 10 % of training steps.
TEST(Report, FinalSuccessAveragesTheLastTenPercentOfTrainingSteps) {
  const fs::path root = temp_dir("final_success");
  // train.steps = 1e3: evaluations at env_step >= 900 count; 899 does not; a NaN success rate is no
  // evaluation.
  make_goal_run(root / "s0", "sac", "Drawbridge", 0, "1e3",
                {{0, 0, 0.0}, {500, 5, 0.2}, {899, 9, 0.4}, {900, 10, 0.6}, {950, 11, kNaN}, {1000, 12, 1.0}},
                false);
  // Evaluated every 150 steps: 900 is the only one in the last 10 %.
  make_goal_run(
      root / "s1", "sac", "Drawbridge", 1, "1e3",
      {{0, 0, 0.0}, {150, 1, 0.1}, {300, 2, 0.1}, {450, 3, 0.1}, {600, 4, 0.2}, {750, 5, 0.3}, {900, 6, 0.4}},
      false);
  // Unfinished at step 600: no evaluation in the last 10 %, so its last one counts.
  make_goal_run(root / "s2", "sac", "Drawbridge", 2, "1e3", {{0, 0, 0.0}, {300, 3, 0.25}, {600, 6, 0.3}},
                false, "interrupted");
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].total_steps, 1000.0);
  EXPECT_DOUBLE_EQ(final_success(runs[0]), 0.8);  // (0.6 + 1.0) / 2
  EXPECT_DOUBLE_EQ(final_success(runs[1]), 0.4);
  EXPECT_DOUBLE_EQ(final_success(runs[2]), 0.3);
  // The boundary is 0.9 * total steps itself, not a grid point.
  RunData edge = runs[1];
  edge.total_steps = 1001;  // 0.9 * 1001 = 900.9: the row at 900 is out, the last row counts
  EXPECT_DOUBLE_EQ(final_success(edge), 0.4);
  edge.rows.back()[0] = 901;  // env_step 901 >= 900.9
  edge.rows.push_back(edge.rows.back());
  edge.rows.back()[0] = 1001;
  edge.rows.back()[7] = 0.6;  // eval_success_rate
  EXPECT_DOUBLE_EQ(final_success(edge), 0.5);
  // A run without success rates has none.
  make_run(root / "flat", "acer", "Hopper", 1, 0, {{0, 0}, {300, 10}});
  EXPECT_TRUE(std::isnan(final_success(load_run((root / "flat").string()))));

  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 1u);
  const GroupResult& g = groups[0];
  EXPECT_EQ(g.success.n, 3);
  EXPECT_DOUBLE_EQ(g.success.mean, 0.5);
  EXPECT_DOUBLE_EQ(g.success.std, std::sqrt((0.09 + 0.01 + 0.04) / 3.0));
  // The success curve on the 150-step grid (the most common interval): 0, 150, ..., 1050. Seed 0's 899 and
  // 900 land on 900, the later one counts; 950 (NaN) and 1000 land on 1050.
  EXPECT_EQ(g.delta, 150.0);
  ASSERT_EQ(g.success_mean.size(), 8u);
  EXPECT_EQ(g.success_n[6], 2);  // 900: seeds 0 and 1
  EXPECT_DOUBLE_EQ(g.success_mean[6], (0.6 + 0.4) / 2);
  EXPECT_EQ(g.success_n[7], 1);  // 1050: seed 0's 1000 (its 950 has no success rate, the 1000 wins anyway)
  // Success AULC per run: seed 1's trapezoids over 0 .. 900: (0.05 + 0.1 + 0.1 + 0.15 + 0.25 + 0.35) / 6.
  std::vector<double> s1 = resample(runs[1].column("env_step"), runs[1].column("eval_success_rate"), 150, 8);
  EXPECT_NEAR(aulc(s1), 1.0 / 6.0, 1e-12);
  EXPECT_EQ(g.success_aulc.n, 3);
  EXPECT_TRUE(g.srd.empty());
  EXPECT_FALSE(g.has_dist);
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// The ASRD paper's Fig. 5 from metrics.csv: a row's dist_hist_k is the per-episode count averaged over the
// training episodes since the previous row, so its counts are dist_hist_k * (episodes - previous episodes).
TEST(Report, DistHistogramCountsFromAveragedRows) {
  EXPECT_EQ(dist_bin_column(7), "dist_hist_07");
  EXPECT_EQ(dist_bin_column(17), "dist_hist_17");
  EXPECT_EQ(dist_bin_label(0), "[0, 2^-8)");
  EXPECT_EQ(dist_bin_label(1), "[2^-8, 2^-7)");
  EXPECT_EQ(dist_bin_label(9), "[2^0, 2^1)");
  EXPECT_EQ(dist_bin_label(16), "[2^7, 2^8)");
  EXPECT_EQ(dist_bin_label(17), "[2^8, inf)");
  // Thirds of 900 steps: (0, 300], (300, 600], (600, 900].
  EXPECT_EQ(training_third(0, 900), 0);
  EXPECT_EQ(training_third(300, 900), 0);
  EXPECT_EQ(training_third(301, 900), 1);
  EXPECT_EQ(training_third(600, 900), 1);
  EXPECT_EQ(training_third(601, 900), 2);
  EXPECT_EQ(training_third(900, 900), 2);

  const fs::path root = temp_dir("dist");
  const std::vector<GoalRow> rows0{
      {0, 0, 0.0},                                                  // before training: NaN bins
      {300, 4, 0.1, 0.5, {{9, 1.5}, {10, 0.25}}},                   // 4 episodes: 6 in bin 9, 1 in bin 10
      {450, 7, 0.2, 0.4, {{9, 0.3333333333}, {17, 0.6666666667}}},  // 3 episodes: 1 and 2 (printed %.10g)
      {600, 10, 0.3, 0.3},                      // NaN bins: nothing (its 3 episodes are lost)
      {601, 12, 0.4, 0.2, {{0, 0.5}, {1, 3}}},  // 2 episodes: 1 and 6
      {900, 15, 0.5, 0.1, {{16, 2}}},           // 3 episodes: 6
  };
  make_goal_run(root / "h0", "hits", "Platforms", 0, "900", rows0, true);
  const RunData r0 = load_run((root / "h0").string());
  const auto h = dist_histogram(r0, 900);
  DistCounts want0{}, want1{}, want2{};
  want0[9] = 6, want0[10] = 1;
  want1[9] = 1, want1[17] = 2;
  want2[0] = 1, want2[1] = 6, want2[16] = 6;
  for (int k = 0; k < kDistBins; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(h[0][static_cast<size_t>(k)], want0[static_cast<size_t>(k)], 1e-8);
    EXPECT_NEAR(h[1][static_cast<size_t>(k)], want1[static_cast<size_t>(k)], 1e-8);
    EXPECT_NEAR(h[2][static_cast<size_t>(k)], want2[static_cast<size_t>(k)], 1e-8);
  }
  // A second seed: the group's histogram is the sum over seeds; its first row is already after training.
  make_goal_run(root / "h1", "hits", "Platforms", 1, "900",
                {{200, 2, 0.0, 0.5, {{9, 2}}}, {900, 5, 0.5, 0.1, {{8, 1}}}}, true);
  // A run without the columns has an all-zero histogram.
  make_goal_run(root / "flat", "sac", "Platforms", 0, "900", {{0, 0, 0.0}, {900, 9, 0.5}}, false);
  EXPECT_EQ(dist_histogram(load_run((root / "flat").string()), 900)[2], DistCounts{});
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 2u);
  const GroupResult& hits = find(groups, "hits", "Platforms-d1");
  ASSERT_TRUE(hits.has_dist);
  EXPECT_EQ(hits.dist_total_steps, 900.0);
  EXPECT_NEAR(hits.dist[0][9], 6 + 4, 1e-8);  // seed 1: 2 episodes x 2
  EXPECT_NEAR(hits.dist[2][8], 3, 1e-8);      // seed 1: 3 episodes x 1
  EXPECT_NEAR(hits.dist[2][16], 6, 1e-8);
  ASSERT_EQ(hits.srd.count("srd_l0_ship_pos"), 1u);
  EXPECT_FALSE(find(groups, "sac", "Platforms-d1").has_dist);
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

// Success-rate and SRD curves (per env), Fig. 5 histograms (per group) and the success tables appear only
// where the runs have the columns; a report of runs without them has none of it.
TEST(Report, GoalOutputsOnlyWhereTheColumnsExist) {
  const fs::path root = temp_dir("goal_outputs");
  for (int seed : {0, 1}) {
    const double b = 0.1 * seed;
    make_goal_run(root / ("hits" + std::to_string(seed)), "hits", "Platforms", seed, "900",
                  {{0, 0, 0.0},
                   {300, 4, 0.2 + b, 0.5, {{9, 1.5}, {10, 0.5}}},
                   {600, 8, 0.4 + b, 0.2, {{8, 1}, {9, 1}}},
                   {900, 12, 0.6 + b, 0.1, {{6, 1}, {7, 2}}}},
                  true);
    make_goal_run(root / ("sac" + std::to_string(seed)), "sac", "Platforms", seed, "900",
                  {{0, 0, 0.0}, {300, 4, 0.1}, {600, 8, 0.2 + b}, {900, 12, 0.3 + b}}, false);
  }
  make_run(root / "hopper", "acer", "Hopper", 1, 0, {{0, 0}, {100, 10}, {200, 20}, {300, 30}});
  std::vector<RunData> runs;
  for (const auto& d : find_runs({root.string()})) runs.push_back(load_run(d));
  const auto groups = analyse_runs(runs);
  ASSERT_EQ(groups.size(), 3u);
  const fs::path out = root / "report";
  ReportOptions opt;
  opt.out_dir = out.string();
  opt.plots = std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
  const ReportFiles files = write_report(groups, opt);

  const std::string success_md = slurp(out / "tables" / "success.md");
  // Only the tasks and algorithms with a success rate (Hopper and acer have none).
  EXPECT_EQ(success_md,
            "| Algorithm | Platforms-d1 |\n|---|---|\n| hits | **0.65 ± 0.05** |\n| sac | 0.35 ± 0.05 |\n");
  EXPECT_EQ(
      slurp(out / "tables" / "success.csv"),
      "algorithm,Platforms-d1_mean,Platforms-d1_std,Platforms-d1_n\n\"hits\",0.65,0.05,2\n\"sac\",0.35,0.05,"
      "2\n");
  EXPECT_TRUE(fs::exists(out / "tables" / "success_aulc.csv"));
  const std::string csv = slurp(out / "results.csv");
  EXPECT_NE(csv.find("success_mean,success_std,success_n,success_aulc_mean,success_aulc_std,success_aulc_n,"
                     "config_diff\n"),
            std::string::npos)
      << csv;
  const std::string task = slurp(out / "tables" / "Platforms-d1.md");
  EXPECT_NE(task.find("| **0.65 ± 0.05** | 2 (2) |"), std::string::npos) << task;
  const auto cj = nlohmann::json::parse(slurp(out / "curves.json"));
  ASSERT_EQ(cj["success"].size(), 1u);  // Platforms only
  EXPECT_EQ(cj["success"][0]["file"], "curves/Platforms-success.png");
  EXPECT_EQ(cj["success"][0]["groups"].size(), 2u);
  ASSERT_EQ(cj["srd"].size(), 1u);
  ASSERT_EQ(cj["srd"][0]["groups"].size(), 1u);  // hits only: the flat sac has no thresholds
  EXPECT_EQ(cj["srd"][0]["groups"][0]["label"], "hits: ship_pos");
  EXPECT_DOUBLE_EQ(cj["srd"][0]["groups"][0]["mean"][3].get<double>(), 0.1);
  ASSERT_EQ(cj["dist"].size(), 1u);
  EXPECT_EQ(cj["dist"][0]["file"], "curves/Platforms-d1-dist-hits.png");
  EXPECT_EQ(cj["dist"][0]["thirds"][0]["label"], "env steps 0–300");
  EXPECT_DOUBLE_EQ(cj["dist"][0]["thirds"][0]["counts"][9].get<double>(), 12.0);  // 2 seeds x 4 x 1.5
  EXPECT_EQ(cj["dist"][0]["bins"][17], "[2^8, inf)");
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("## Success rate (last 10 % of training steps)"), std::string::npos) << md;
  EXPECT_EQ(md.find("Hopper: success rate"), std::string::npos) << md;
  if (opt.plots) {
    EXPECT_TRUE(files.plot_error.empty()) << files.plot_error;
    for (const char* png :
         {"curves/Platforms-success.png", "curves/Platforms-srd.png", "curves/Platforms-d1-dist-hits.png"}) {
      ASSERT_TRUE(fs::exists(out / png)) << png;
      EXPECT_GT(fs::file_size(out / png), 10000u) << png;
      EXPECT_EQ(slurp(out / png).substr(1, 3), "PNG");
      EXPECT_NE(std::find(files.pngs.begin(), files.pngs.end(), png), files.pngs.end()) << png;
      EXPECT_NE(md.find(std::string("](") + png + ")"), std::string::npos) << png;
    }
    for (const char* png : {"curves/Hopper-success.png", "curves/Hopper-srd.png",
                            "curves/Platforms-d1-dist-sac.png", "curves/Hopper-d1-dist-acer.png"})
      EXPECT_FALSE(fs::exists(out / png)) << png;
    EXPECT_EQ(files.pngs.size(), 5u);  // + the two task figures
  }

  // Without goal columns (or with NaN success rates only, as the trainer writes for other tasks): none of
  // it, and results.csv keeps its columns.
  const fs::path out2 = root / "report_hopper";
  opt.out_dir = out2.string();
  const auto hopper = analyse_runs({load_run((root / "hopper").string())});
  const ReportFiles files2 = write_report(hopper, opt);
  for (const char* f : {"tables/success.md", "tables/success.csv", "tables/success_aulc.md",
                        "tables/success_aulc.csv", "curves/Hopper-success.png", "curves/Hopper-srd.png"})
    EXPECT_FALSE(fs::exists(out2 / f)) << f;
  const auto cj2 = nlohmann::json::parse(slurp(out2 / "curves.json"));
  EXPECT_FALSE(cj2.contains("success"));
  EXPECT_FALSE(cj2.contains("srd"));
  EXPECT_FALSE(cj2.contains("dist"));
  EXPECT_EQ(slurp(out2 / "results.csv").substr(0, slurp(out2 / "results.csv").find('\n')),
            "env,time_divisor,algo,variant,runs,finished,final_step,final_mean,final_std,final_n,aulc_mean,"
            "aulc_std,smoothness_mean,smoothness_std,hf_share_mean,hf_share_std,success_mean,success_std,"
            "config_diff");
  const std::string md2 = slurp(out2 / "report.md");
  EXPECT_EQ(md2.find("uccess rate ("), std::string::npos) << md2;
  EXPECT_EQ(md2.find("Goal tasks"), std::string::npos) << md2;
  if (opt.plots) {
    EXPECT_EQ(files2.pngs, (std::vector<std::string>{"curves/Hopper-d1.png"}));
  }
  if (!std::getenv("FINERL_KEEP_TEST_OUTPUT")) fs::remove_all(root);
}

TEST(Report, BadRunFoldersAreNamed) {
  const fs::path root = temp_dir("bad");
  fs::create_directories(root / "empty");
  EXPECT_THROW(load_run((root / "empty").string()), IoError);
  std::ofstream(root / "empty" / "config.yaml") << "run:\n  algo: acer\n";
  std::ofstream(root / "empty" / "metrics.csv") << "env_step,eval_return_mean\n0,1\n";
  try {
    load_run((root / "empty").string());
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("run.env"), std::string::npos) << e.what();
  }
  EXPECT_THROW(find_runs({(root / "nope").string()}), IoError);
  // Integers of a hand-edited config.yaml are range-checked before the cast.
  for (const auto& [field, value] :
       std::vector<std::pair<std::string, std::string>>{{"env.time_divisor", "1e300"},
                                                        {"env.time_divisor", "0"},
                                                        {"env.time_divisor", "2.5"},
                                                        {"run.seed", "1e300"},
                                                        {"run.seed", "nan"}}) {
    const bool d = field == "env.time_divisor";
    std::ofstream(root / "empty" / "config.yaml")
        << "run:\n  algo: acer\n  env: Pendulum\n  seed: " << (d ? "0" : value)
        << "\nenv:\n  time_divisor: " << (d ? value : "1") << "\n";
    try {
      load_run((root / "empty").string());
      ADD_FAILURE() << field << " = " << value << " accepted";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(field + " = " + value + " is not an integer in ["),
                std::string::npos)
          << e.what();
    }
  }
  fs::remove_all(root);
}

TEST(Report, FarApartStepsGetACoarserGridNotBillionsOfPoints) {
  const fs::path root = temp_dir("far");
  make_run(root / "run", "acer", "Pendulum", 1, 0, {{0, -1}, {1, -1}, {2, -1}, {1e15, -0.5}});
  const auto groups = analyse_runs({load_run((root / "run").string())});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_LE(groups[0].steps.size(), kMaxGridPoints);
  EXPECT_GT(groups[0].steps.size(), kMaxGridPoints / 2);
  EXPECT_GE(groups[0].steps.back(), 1e15);
  EXPECT_DOUBLE_EQ(groups[0].final_return.mean, -0.5);
  fs::remove_all(root);
}

}  // namespace
}  // namespace finerl
