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
  ASSERT_EQ(layout.size(), 3u);  // Hopper-d1, Hopper-d2, Hopper-all-d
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
