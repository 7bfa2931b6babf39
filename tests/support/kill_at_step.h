#pragma once
// Shared by the tests of the atomic report replacement (tests/report/report_dir_test.cc, in
// process) and of the command (tests/cli/cli_replace_test.cc, smc_repro itself): run a child
// with the test hook of report_dir.h (SMC_TEST_STOP_AT=<step>), wait until it stops there,
// and kill it with SIGKILL, as a crash at that instant would.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <string>

namespace smc::test_support {

// Forks; the child sets SMC_TEST_STOP_AT=step and runs `child` (which may exec), then exits.
// Returns true when the child stopped at the step (and was then killed), false when it ended
// without reaching it. `child_pid` (if given) receives the child's PID.
inline bool KillAtStep(const std::string& step, const std::function<void()>& child,
                       pid_t* child_pid = nullptr) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("SMC_TEST_STOP_AT", step.c_str(), 1);
    child();
    _exit(0);
  }
  if (child_pid) *child_pid = pid;
  int status = 0;
  waitpid(pid, &status, WUNTRACED);
  const bool stopped = WIFSTOPPED(status);
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return stopped;
}

}  // namespace smc::test_support
