#pragma once
// Compiling and running a generated policy header at test time (tests/policy/header_driver.cpp) with the
// system compiler, as a user would: FINERL_CXX and FINERL_HEADER_DRIVER are set by the test's CMakeLists.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace finerl::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("finerl_" + name + "_" + std::to_string(static_cast<long long>(::getpid())));
  std::filesystem::create_directories(d);
  return d;
}

inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

inline void write_floats(const std::filesystem::path& p, const std::vector<float>& v) {
  std::ofstream f(p, std::ios::binary);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
}

inline std::vector<float> read_floats(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::vector<float> v;
  float x;
  while (f.read(reinterpret_cast<char*>(&x), sizeof x)) v.push_back(x);
  return v;
}

// Runs `cmd`; returns its exit status and puts its output (stdout + stderr) into `output`.
inline int run_command(const std::string& cmd, std::string& output) {
  output.clear();
  std::FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Compiles the driver against `header` (namespace `ns`) with the project's warning flags as errors, so the
// generated code is also checked to be warning-free. Fails the test (and returns false) when it does not build.
inline bool compile_driver(const std::filesystem::path& header, const std::string& ns,
                           const std::filesystem::path& binary, bool ar1 = false) {
  const std::string cmd =
      std::string(FINERL_CXX) +
      " -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wold-style-cast -Werror"
      " -DPOLICY_HEADER='\"" +
      header.string() + "\"' -DPOLICY_NS=" + ns + (ar1 ? " -DPOLICY_AR1" : "") + " " + FINERL_HEADER_DRIVER +
      " -o " + binary.string();
  std::string out;
  const int rc = run_command(cmd, out);
  EXPECT_EQ(rc, 0) << cmd << "\n" << out.substr(0, 4000);
  return rc == 0;
}

// The driver's actions for `obs` (n x obs_dim floats): forward(), or behaviour() after reset(seed).
inline std::vector<float> run_driver(const std::filesystem::path& binary, const std::vector<float>& obs,
                                     const std::filesystem::path& dir, const std::string& mode = "forward",
                                     unsigned long long seed = 0) {
  write_floats(dir / "obs.bin", obs);
  std::string out;
  // Appended piece by piece (GCC 12 warns, wrongly, about operator+ on a temporary: -Wrestrict).
  std::string cmd = binary.string();
  cmd += ' ';
  cmd += mode;
  cmd += ' ';
  cmd += (dir / "obs.bin").string();
  cmd += ' ';
  cmd += (dir / "act.bin").string();
  if (mode == "behaviour") {
    cmd += ' ';
    cmd += std::to_string(seed);
  }
  EXPECT_EQ(run_command(cmd, out), 0) << cmd << "\n" << out;
  return read_floats(dir / "act.bin");
}

}  // namespace finerl::test
