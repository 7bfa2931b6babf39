// `smc_repro watch` (runner/watch.h), driven as a user would: it writes the reports, then a
// rewritten figure28.yaml gives a regenerated Figure 28 (and Figure 27, its diagram) and nothing
// else; a broken save prints the error and the watch goes on; SIGTERM ends it with exit 0. Every
// wait is bounded. Run with inotify and with the polling fallback.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_helpers.h"

extern char** environ;

namespace smc::cli_test {
namespace {

using namespace std::chrono_literals;

// figure27/28 and table13 with their model and reference, in a folder of their own.
fs::path WatchFixture(const std::string& name) {
  const fs::path dir = Scratch("watch_" + name);
  const fs::path src(SMC_SOURCE_ROOT);
  for (const char* sub : {"scenarios", "models", "reference"}) fs::create_directories(dir / sub);
  for (const char* s : {"figure27.yaml", "figure28.yaml", "table13.yaml"})
    fs::copy_file(src / "scenarios" / s, dir / "scenarios" / s);
  fs::copy_file(src / "models" / "suboff_6kt.yaml", dir / "models" / "suboff_6kt.yaml");
  fs::copy_file(src / "reference" / "thesis_tables.yaml", dir / "reference" / "thesis_tables.yaml");
  return dir;
}

// A watch process whose stdout comes through a pipe (each wait blocks on it, no sleeping poll)
// and whose stderr goes to a file of `dir`.
class WatchProcess {
 public:
  WatchProcess(const fs::path& dir, bool poll) : dir_(dir) {
    const std::string bin = SMC_REPRO_BIN, scenarios = (dir / "scenarios").string(),
                      out = (dir / "reports").string(), store = (dir / "store").string();
    std::vector<std::string> args = {bin, "watch", "--scenarios", scenarios, "--out", out, "--store", store};
    if (poll) args.push_back("--poll");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) return;
    read_fd_ = pipe_fds[0];
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
    posix_spawn_file_actions_addopen(&actions, 2, (dir / "watch.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> env_text;
    for (char** e = environ; *e; ++e)
      if (std::string(*e).rfind("SMC_NO_STORE=", 0) != 0) env_text.push_back(*e);  // the store on
    std::vector<char*> env;
    for (auto& e : env_text) env.push_back(e.data());
    env.push_back(nullptr);
    spawned_ = posix_spawn(&pid_, bin.c_str(), &actions, nullptr, argv.data(), env.data()) == 0;
    posix_spawn_file_actions_destroy(&actions);
    close(pipe_fds[1]);
  }
  ~WatchProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (read_fd_ >= 0) close(read_fd_);
  }
  bool spawned() const { return spawned_; }
  // Everything stdout has written so far.
  std::string Out() const {
    Drain(0ms);
    return out_;
  }
  // Waits (at most `limit`) until stdout holds `text` at or after `from`; its position or npos.
  std::size_t WaitFor(const std::string& text, std::size_t from, std::chrono::seconds limit = 60s) const {
    const auto end = std::chrono::steady_clock::now() + limit;
    for (;;) {
      if (const std::size_t at = out_.find(text, from); at != std::string::npos) return at;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      if (ended_ || left <= 0ms) return std::string::npos;
      Drain(left);
    }
  }
  int Stop() {
    kill(pid_, SIGTERM);
    // What it writes until it closes its stdout (at most 60 s), read before waiting for it so
    // that a full pipe cannot hold it.
    const auto end = std::chrono::steady_clock::now() + 60s;
    while (!ended_ && std::chrono::steady_clock::now() < end) Drain(100ms);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  // Appends what the pipe holds, waiting at most `first` for the first bytes (0: none).
  void Drain(std::chrono::milliseconds first) const {
    if (read_fd_ < 0 || ended_) return;
    pollfd p{read_fd_, POLLIN, 0};
    int wait_ms = static_cast<int>(first.count());
    while (poll(&p, 1, wait_ms) > 0) {
      char buf[4096];
      const ssize_t n = read(read_fd_, buf, sizeof buf);
      if (n <= 0) {  // end of file: the process closed its stdout
        ended_ = true;
        return;
      }
      out_.append(buf, static_cast<std::size_t>(n));
      wait_ms = 0;
    }
  }

  fs::path dir_;
  pid_t pid_ = -1;
  bool spawned_ = false;
  int read_fd_ = -1;
  mutable std::string out_;
  mutable bool ended_ = false;
};

void Rewrite(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = Read(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), to);
  const fs::path tmp = file.string() + ".new";  // as an editor saves: a new file renamed onto it
  std::ofstream(tmp, std::ios::binary) << text;
  fs::rename(tmp, file);
}

void RerunsTheFigureAfterASave(bool poll) {
  const fs::path dir = WatchFixture(poll ? "poll" : "inotify");
  WatchProcess watch(dir, poll);
  ASSERT_TRUE(watch.spawned());
  const std::size_t ready = watch.WaitFor("watch: watching", 0);
  ASSERT_NE(ready, std::string::npos) << watch.Out() << Read(dir / "watch.err");
  EXPECT_NE(watch.Out().find(poll ? "(polling)" : "(inotify)"), std::string::npos);
  const std::string before = Read(dir / "reports" / "figure28" / "result.json");

  Rewrite(dir / "scenarios" / "figure28.yaml", "sample_dt_s: 0.5", "sample_dt_s: 0.25");
  const std::size_t f28 = watch.WaitFor("figure28: recomputed", ready);
  ASSERT_NE(f28, std::string::npos) << watch.Out() << Read(dir / "watch.err");
  ASSERT_NE(watch.WaitFor("figure27: recomputed", ready), std::string::npos) << watch.Out();
  EXPECT_NE(watch.Out().find("figure28.yaml changed", f28), std::string::npos) << watch.Out();
  EXPECT_NE(watch.Out().find("changed cells", f28), std::string::npos) << watch.Out();
  EXPECT_EQ(watch.Out().find("table13:", ready), std::string::npos) << "table13 does not read figure28.yaml";
  const nlohmann::json after = nlohmann::json::parse(Read(dir / "reports" / "figure28" / "result.json"));
  EXPECT_NE(before, after.dump());
  EXPECT_EQ(after["scenario"]["simulation"]["sample_dt_s"].get<double>(), 0.25);

  const std::size_t mark = watch.Out().size();
  Rewrite(dir / "scenarios" / "table13.yaml", "name: table13", "name: [table13");  // bad YAML
  const std::size_t error = watch.WaitFor("error: ", mark);
  ASSERT_NE(error, std::string::npos) << watch.Out();
  EXPECT_NE(watch.Out().find("table13.yaml", error), std::string::npos) << watch.Out();
  EXPECT_NE(watch.Out().find("still watching", error), std::string::npos) << watch.Out();
  Rewrite(dir / "scenarios" / "table13.yaml", "name: [table13", "name: table13");
  EXPECT_NE(watch.WaitFor("table13: reused", error), std::string::npos) << watch.Out();

  EXPECT_EQ(watch.Stop(), 0);
  EXPECT_NE(watch.Out().find("watch: stopped"), std::string::npos) << watch.Out();
}

TEST(WatchCli, RerunsTheFigureAfterASaveWithInotify) { RerunsTheFigureAfterASave(false); }
TEST(WatchCli, RerunsTheFigureAfterASaveWhenPolling) { RerunsTheFigureAfterASave(true); }

}  // namespace
}  // namespace smc::cli_test
