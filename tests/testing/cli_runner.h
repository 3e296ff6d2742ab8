// SPDX-License-Identifier: MIT
// Runs the real `identify` binary (RAILID_IDENTIFY_PATH) for CLI tests.
#ifndef RAILID_TESTING_CLI_RUNNER_H_
#define RAILID_TESTING_CLI_RUNNER_H_

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "testing/test_util.h"

namespace railid {
namespace testing {

struct RunResult {
  int exit_code = -1;  // 128 + signal when killed by a signal
  std::string out;
  std::string err;
  bool timed_out = false;  // killed after the timeout (a test failure)
};

// Runs argv[0] (a path) with argv[1..] in folder `cwd` ("" = current),
// capturing both streams through files (no pipe deadlock, no shell quoting).
// With timeout_s > 0 the child's process group (it and what it starts, e.g.
// mpirun's ranks) is killed after that many seconds, and the test fails.
inline RunResult RunProgram(std::vector<std::string> argv_storage,
                            const std::string& cwd = "",
                            double timeout_s = 0.0) {
  const TempDir capture("railid_cli");
  const std::string out_path = capture.Path("stdout");
  const std::string err_path = capture.Path("stderr");
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int out =
        ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err =
        ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0)
      ::_exit(126);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  RunResult result;
  int status = 0;
  if (pid < 0) {
    ADD_FAILURE() << "cannot run " << argv_storage[0];
    return result;
  }
  pid_t done = 0;
  if (timeout_s > 0.0) {
    constexpr int kPollMicroseconds = 10000;
    const int polls = static_cast<int>(timeout_s * 1e6 / kPollMicroseconds);
    for (int i = 0; i <= polls && done == 0; ++i) {
      done = ::waitpid(pid, &status, WNOHANG);
      if (done == 0) ::usleep(kPollMicroseconds);
    }
    if (done == 0) {
      ::kill(-pid, SIGKILL);
      result.timed_out = true;
      ADD_FAILURE() << argv_storage[0] << " still running after " << timeout_s
                    << " s: killed";
    }
  }
  if (done != pid && ::waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "cannot wait for " << argv_storage[0];
    return result;
  }
  result.exit_code =
      WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = ReadFile(out_path);
  result.err = ReadFile(err_path);
  return result;
}

// Runs identify (RAILID_IDENTIFY_PATH) with `args` in folder `cwd`.
inline RunResult RunIdentify(const std::vector<std::string>& args,
                             const std::string& cwd = "") {
  std::vector<std::string> argv = {RAILID_IDENTIFY_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  return RunProgram(argv, cwd);
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTING_CLI_RUNNER_H_
