// SPDX-License-Identifier: MIT
// MpiMap on two ranks (mpirun, MPI build only) against a plain loop: the same
// results in index order, both ranks used, and a task failing on rank 1 only
// rethrown on rank 0 with its kind and message, no rank left waiting.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "testing/cli_runner.h"

namespace railid {
namespace mpi_map_mpi_test {

// Far above the second a run takes, so that only a hang reaches it.
constexpr double kTimeoutSeconds = 60.0;
constexpr int kTasks = 20;  // as mpi_map_probe.cc

testing::RunResult Probe(const std::string& mode) {
  return testing::RunProgram({RAILID_MPIEXEC,
                              "--oversubscribe",
                              "--allow-run-as-root",
                              "-np",
                              "2",
                              RAILID_MPI_PROBE_PATH,
                              mode},
                             "",
                             kTimeoutSeconds);
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(MpiMap, TwoRanksGiveThePlainLoopsResultsInOrder) {
  const testing::RunResult r = Probe("squares");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> loop;
  for (int k = 0; k < kTasks; ++k) loop.push_back(std::to_string(k * k));
  EXPECT_EQ(Lines(r.out), loop);
}

TEST(MpiMap, BothRanksTakeTasks) {
  const testing::RunResult r = Probe("ranks");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> ranks = Lines(r.out);
  EXPECT_EQ(ranks.size(), static_cast<std::size_t>(kTasks));
  EXPECT_EQ(std::set<std::string>(ranks.begin(), ranks.end()),
            (std::set<std::string>{"0", "1"}));
}

TEST(MpiMap, AFailureOnRankOneIsRethrownOnRankZeroWithItsKind) {
  testing::RunResult r = Probe("input");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.out,
              ::testing::MatchesRegex(
                  "InputError\\|d[0-9]+\\.json: /record: bad on rank 1\n"));
  r = Probe("internal");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("check failed: k < 0: k = "));
  EXPECT_THAT(r.out, ::testing::StartsWith("InternalError|"));
  r = Probe("other");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.out, "runtime_error|out of range on rank 1\n");
}

}  // namespace mpi_map_mpi_test
}  // namespace railid
