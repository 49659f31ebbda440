// Report on synthetic run folders with known values: grouping, resampling, means, stds, AULC, tables,
// figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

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
  EXPECT_NE(final_md.find("| acer | **10.0 ± 0.0** | 31.0 ± 23.3 | **80.0 ± 0.0** |"), std::string::npos)
      << final_md;
  EXPECT_NE(final_md.find("| susacer (e0=2) |  | **100.0 ± 0.0** |  |"), std::string::npos) << final_md;
  const std::string task = slurp(out / "tables" / "Hopper-d1.md");
  // Lowest action change and HF share are best; the susacer e0=2 run has both.
  EXPECT_NE(task.find("| susacer (e0=2) | **100.0 ± 0.0** | **67.5 ± 0.0** | **0.0100 ± 0.0000** | "
                      "**0.050 ± 0.000** | **1.00 ± 0.00** | 1 (1) | 300 |"),
            std::string::npos)
      << task;
  EXPECT_NE(task.find("| susacer (e0=4) | 35.0 ± 0.0 | 22.5 ± 2.5 |"), std::string::npos) << task;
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
  fs::remove_all(root);
}

}  // namespace
}  // namespace finerl
