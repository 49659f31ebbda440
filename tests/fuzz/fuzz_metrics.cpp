// libFuzzer target `metrics`: the run-folder reader of `finerl report` (load_run, src/train/report_data.cpp;
// docs/report.md) on a fuzzed metrics.csv, status.json and config.yaml. The input is metrics.csv, optionally
// followed by a NUL byte and status.json, and another NUL byte and config.yaml. Each input is read from a run
// whose config.yaml records train.steps, from one whose config.yaml does not (total_steps then comes from
// status.json or the last row), and, when the input has one, from a run with the input's config.yaml. The
// per-run readers of the report (columns, final success, the distance histogram, resampling onto a fixed grid)
// and the group analysis (analyse_runs: step grid, curves, tables) then run on what was read.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "finerl/train/report.hpp"
#include "fuzz_common.hpp"

namespace {

namespace fs = std::filesystem;
using finerl::fuzz::check;
using finerl::fuzz::documented;

void write(const fs::path& p, std::string_view text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

struct RunDirs {
  fs::path root, with_steps, without_steps, own_config;
  RunDirs() {
    root = fs::temp_directory_path() / ("finerl-fuzz-metrics-" + std::to_string(::getpid()));
    with_steps = root / "with-steps";
    without_steps = root / "without-steps";
    own_config = root / "own-config";
    fs::create_directories(own_config);
    fs::create_directories(with_steps);
    fs::create_directories(without_steps);
    const std::string common =
        "env:\n  time_divisor: 3\nrun:\n  algo: hac\n  env: Drawbridge\n  seed: 0\nsrd:\n  mode: asrd\n";
    write(with_steps / "config.yaml", common + "train:\n  steps: 3000\n");
    write(without_steps / "config.yaml", common);
  }
  ~RunDirs() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

void read_run(const fs::path& dir, std::string_view csv, std::string_view status, bool has_status) {
  write(dir / "metrics.csv", csv);
  if (has_status)
    write(dir / "status.json", status);
  else
    fs::remove(dir / "status.json");
  finerl::RunData run;
  if (!documented("load_run", [&] { run = finerl::load_run(dir.string()); })) return;
  for (const auto& row : run.rows) check(row.size() == run.columns.size(), "a metrics row of another width");
  check(!(run.total_steps < 0), "load_run: negative total_steps");
  const auto steps = run.column("env_step");
  check(steps.size() == run.rows.size(), "RunData::column has another length than the rows");
  run.has_values("eval_success_rate");
  finerl::final_success(run);
  finerl::dist_histogram(run, run.total_steps);
  const auto curve = finerl::resample(steps, run.column("eval_return_mean"), 100.0, 31);
  check(curve.size() == 31, "resample: wrong number of points");
  finerl::aulc(curve);
  finerl::stat_of(curve);
  std::vector<finerl::GroupResult> groups;
  if (!documented("analyse_runs", [&] { groups = finerl::analyse_runs({run}); })) return;
  check(groups.size() == 1, "analyse_runs: one run must make one group");
  check(groups[0].steps.size() <= finerl::kMaxGridPoints, "analyse_runs: step grid over kMaxGridPoints");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const RunDirs dirs;
  const std::string_view input = finerl::fuzz::as_text(data, size);
  const size_t nul = input.find('\0');
  const std::string_view csv = input.substr(0, nul);
  const bool has_status = nul != std::string_view::npos;
  std::string_view status = has_status ? input.substr(nul + 1) : std::string_view();
  const size_t nul2 = status.find('\0');
  const bool has_config = nul2 != std::string_view::npos;
  const std::string_view config = has_config ? status.substr(nul2 + 1) : std::string_view();
  status = status.substr(0, nul2);
  read_run(dirs.with_steps, csv, status, has_status);
  read_run(dirs.without_steps, csv, status, has_status);
  if (has_config) {
    write(dirs.own_config / "config.yaml", config);
    read_run(dirs.own_config, csv, status, has_status);
  }
  return 0;
}
