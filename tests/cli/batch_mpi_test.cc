// SPDX-License-Identifier: MIT
// `mpirun -np 2 identify batch ... --mpi` (MPI build only): the same files
// as one thread, and failures (in validation on rank 0, in the fits on any
// rank) end every rank with exit code 2 and one message, nothing written and
// no rank left waiting (each run has a timeout).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "testing/batch_fixtures.h"
#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace batch_mpi_test {

using ::testing::HasSubstr;
using testing::RunResult;

// Far above the few seconds a run takes, so that only a hang reaches it.
constexpr double kTimeoutSeconds = 120.0;

int Count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos;
       at = text.find(part, at + 1))
    ++n;
  return n;
}

RunResult MpiBatch(const std::string& list,
                   const std::string& out,
                   const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {RAILID_MPIEXEC,
                                   "--oversubscribe",
                                   "--allow-run-as-root",
                                   "-np",
                                   "2",
                                   RAILID_IDENTIFY_PATH,
                                   "batch",
                                   list,
                                   "--out",
                                   out,
                                   "--mpi",
                                   "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return testing::RunProgram(argv, "", kTimeoutSeconds);
}

std::vector<std::string> FitOptions() { return testing::BatchFitOptions(); }

TEST(IdentifyBatchMpi, TwoRanksWriteWhatOneThreadWrites) {
  const testing::TempDir dir("railid_batch_mpi");
  const std::string list = testing::WriteBatchCampaign(dir);
  std::vector<std::string> args = {
      "batch", list, "--out", dir.Path("j1"), "-j", "1", "-q"};
  for (const std::string& o : FitOptions()) args.push_back(o);
  const RunResult threads = testing::RunIdentify(args);
  ASSERT_EQ(threads.exit_code, 0) << threads.err;
  const RunResult mpi = MpiBatch(list, dir.Path("mpi"), FitOptions());
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  EXPECT_EQ(testing::ExpectSameResults(dir.Path("j1"), dir.Path("mpi")), 4);
}

TEST(IdentifyBatchMpi, AFailingFitStopsEveryRankWithOneMessage) {
  const testing::TempDir dir("railid_batch_mpi");
  const std::string list = testing::WriteBatchCampaign(dir);
  // Every dataset validates; each fit (on both ranks) rejects the name.
  const RunResult r = MpiBatch(
      list, dir.Path("out"), {"--method", "local", "--free", "s,nosuch"});
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Count(r.err, "identify: error: --free: "), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("nosuch"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("out")));
}

TEST(IdentifyBatchMpi, AnInvalidListIsReportedOnceByRankZero) {
  const testing::TempDir dir("railid_batch_mpi");
  testing::WriteBatchCampaign(dir);
  const std::string bad = dir.File("data/bad.txt", "a.json\nzz.json\n");
  RunResult r = MpiBatch(bad, dir.Path("out"), FitOptions());
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Count(r.err, bad + ": line 2: dataset \"zz.json\""), 1) << r.err;

  r = MpiBatch(dir.Path("data/list.txt"), dir.Path("out"), {"-j", "2"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Count(r.err, "-j and --mpi exclude each other"), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("out")));
}

}  // namespace batch_mpi_test
}  // namespace railid
