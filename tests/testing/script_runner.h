// SPDX-License-Identifier: MIT
// Runs the tools/ Python scripts from tests (the plot scripts' tests).
#ifndef RAILID_TESTS_TESTING_SCRIPT_RUNNER_H_
#define RAILID_TESTS_TESTING_SCRIPT_RUNNER_H_

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "testing/test_util.h"

namespace railid {
namespace testing {

struct ScriptRun {
  int exit_code = -1;
  std::string err;
};

/// Runs /usr/bin/python3 `script` `args` (stdout to /dev/null), capturing
/// its exit code and stderr.
inline ScriptRun RunPythonScript(const std::string& script,
                                 const std::vector<std::string>& args) {
  const TempDir capture("railid_plot_err");
  const std::string err_path = capture.Path("stderr");
  std::vector<std::string> storage = {"/usr/bin/python3", script};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int err =
        ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    if (err < 0 || null < 0 || ::dup2(err, 2) < 0 || ::dup2(null, 1) < 0) {
      ::_exit(126);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ScriptRun run;
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "cannot run " << script;
    return run;
  }
  run.exit_code =
      WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.err = ReadFile(err_path);
  return run;
}

/// Whether /usr/bin/python3 has matplotlib (the plot tests skip without).
inline bool HaveMatplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") ==
         0;
}

/// Expects a PNG file at `path` (its signature).
inline void ExpectPng(const std::string& path) {
  static const std::string kPngSignature = "\x89PNG\r\n\x1a\n";
  SCOPED_TRACE(path);
  const std::string png = ReadFile(path);
  ASSERT_GT(png.size(), kPngSignature.size());
  EXPECT_EQ(png.substr(0, kPngSignature.size()), kPngSignature);
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTS_TESTING_SCRIPT_RUNNER_H_
