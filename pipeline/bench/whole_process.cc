#include "pipeline/bench/whole_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace smc::bench {
namespace {

// Environment of a user's shell: without the variables of the make that runs the
// bench (a jobserver, MAKELEVEL), which would change what a nested make does.
std::vector<char*> UserEnvironment() {
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string v = *e;
    if (v.rfind("MAKEFLAGS=", 0) == 0 || v.rfind("MFLAGS=", 0) == 0 ||
        v.rfind("MAKELEVEL=", 0) == 0 || v.rfind("MAKEOVERRIDES=", 0) == 0)
      continue;
    env.push_back(*e);
  }
  env.push_back(nullptr);
  return env;
}

struct Seconds {
  double wall = -1, cpu = -1;  // cpu: user + system of the process and its children
};

// Times one run of argv (output discarded); negative times when it fails.
Seconds Run(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> env = UserEnvironment();
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return {};
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                     1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  return {wall, cpu};
}

// Median and fastest wall time, median CPU time. On a machine shared with other work
// the wall times grow with the load; the CPU times much less.
struct Timing {
  double median_s = -1, fastest_s = -1, cpu_s = -1;
};

Timing Time(const std::vector<std::string>& argv, int repetitions) {
  Run(argv);  // warm the page cache
  std::vector<double> wall, cpu;
  for (int i = 0; i < repetitions; ++i) {
    const Seconds t = Run(argv);
    if (t.wall < 0) return {};
    wall.push_back(t.wall);
    cpu.push_back(t.cpu);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], wall.front(), cpu[cpu.size() / 2]};
}

struct Command {
  std::string name;
  std::vector<std::string> argv;
  double target_ms, before_ms;  // before: measured before the speed work (docs/building.md)
  int repetitions;
  const Command* subtract = nullptr;  // report the time added to this command's
};

// "load 1.23 0.98 0.75 (1, 5, 15 min), 2 cores": wall times on a shared machine grow with it.
std::string MachineLoad() {
  double l1 = -1, l5 = -1, l15 = -1;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &l1, &l5, &l15) != 3) l1 = l5 = l15 = -1;
    std::fclose(f);
  }
  char line[128];
  std::snprintf(line, sizeof line, "load %.2f %.2f %.2f (1, 5, 15 min), %ld cores", l1, l5, l15,
                sysconf(_SC_NPROCESSORS_ONLN));
  return line;
}

}  // namespace

int RunWholeProcessBench() {
  const std::string root = SMC_SOURCE_ROOT, build = SMC_BUILD_DIR;
  const std::string repro = build + "/pipeline/smc_repro";
  const std::string out = (std::filesystem::temp_directory_path() / "smc_bench_reports").string();
  auto run = [&](const std::string& name) {
    return std::vector<std::string>{repro, "run", "--scenario", root + "/scenarios/" + name + ".yaml",
                                    "--out", out + "/" + name};
  };
  const Command figure28{"smc_repro run figure28 (render, report)", run("figure28"), 100, 520, 21};
  const std::vector<Command> commands = {
      {"smc_repro --help", {repro, "--help"}, 20, 80, 20},
      {"smc_repro run table13", run("table13"), 30, 310, 21},
      figure28,
      {"make run figure28 (nothing to build), added", {"make", "-s", "-C", root, "BUILD=" + build,
        "run", "SCENARIO=scenarios/figure28.yaml", "OUT=" + out + "/make_figure28"},
       300, 3700 - 520, 5, &figure28},
  };
  std::printf("machine before the whole-process timings: %s\n", MachineLoad().c_str());
  std::printf("%-46s %10s %10s %10s %10s %10s\n", "whole process (wall; cpu)", "median ms",
              "fastest", "cpu", "target", "before");
  int missed = 0;
  Timing figure28_timing;
  for (const Command& c : commands) {
    Timing t = Time(c.argv, c.repetitions);
    if (c.name == figure28.name) figure28_timing = t;
    if (t.median_s < 0) {
      std::printf("%-46s failed: %s\n", c.name.c_str(), c.argv[0].c_str());
      ++missed;
      continue;
    }
    if (c.subtract != nullptr)
      t = {t.median_s - figure28_timing.median_s, t.fastest_s - figure28_timing.fastest_s,
           t.cpu_s - figure28_timing.cpu_s};
    const bool ok = 1e3 * t.median_s <= c.target_ms;
    missed += !ok;
    std::printf("%-46s %10.1f %10.1f %10.1f %7.0f ms %7.0f ms %s\n", c.name.c_str(),
                1e3 * t.median_s, 1e3 * t.fastest_s, 1e3 * t.cpu_s, c.target_ms, c.before_ms,
                ok ? "ok" : "SLOW");
  }
  std::printf("machine after: %s\n", MachineLoad().c_str());
  std::filesystem::remove_all(out);
  return missed;
}

}  // namespace smc::bench
