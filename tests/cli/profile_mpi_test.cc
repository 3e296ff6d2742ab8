// SPDX-License-Identifier: MIT
// `mpirun -np 2 identify profile ... --mpi` (MPI build only) writes the same
// bytes as one thread, and a bad option is reported once, by rank 0.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace profile_mpi_test {

using ::testing::HasSubstr;
using testing::RunResult;

// Far above the seconds a run takes, so that only a hang reaches it.
constexpr double kTimeoutSeconds = 120.0;

const std::string kSource = RAILID_SOURCE_DIR;

// A 6 s record at 50 m/s (300 m): five 100 m windows every 50 m, in three
// chains of two.
std::string MakeDataset(const testing::TempDir& dir) {
  const RunResult r = testing::RunIdentify(
      {"simulate",
       "-q",
       "--params",
       kSource + "/datasets/params/manchester_ballasted.json",
       "--irregularity",
       kSource + "/datasets/irregularity/german_low_rough.json",
       "--duration",
       "6",
       "--rate",
       "256",
       "--noise",
       "2%",
       "--free",
       "s,k"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir.File("d.json", r.out);
}

std::vector<std::string> Profile(const std::string& dataset) {
  return {"profile",
          dataset,
          "--window",
          "100",
          "--step",
          "50",
          "--chain",
          "2",
          "-q"};
}

RunResult MpiProfile(std::vector<std::string> args) {
  std::vector<std::string> argv = {RAILID_MPIEXEC,
                                   "--oversubscribe",
                                   "--allow-run-as-root",
                                   "-np",
                                   "2",
                                   RAILID_IDENTIFY_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back("--mpi");
  return testing::RunProgram(argv, "", kTimeoutSeconds);
}

TEST(IdentifyProfileMpi, TwoRanksWriteWhatOneThreadWrites) {
  const testing::TempDir dir("railid_profile_mpi");
  const std::string dataset = MakeDataset(dir);
  std::vector<std::string> one = Profile(dataset);
  one.insert(one.end(), {"-j", "1", "--out", dir.Path("j1.json")});
  const RunResult threads = testing::RunIdentify(one);
  ASSERT_EQ(threads.exit_code, 0) << threads.err;
  std::vector<std::string> mpi = Profile(dataset);
  mpi.insert(mpi.end(), {"--out", dir.Path("mpi.json")});
  const RunResult ranks = MpiProfile(mpi);
  ASSERT_FALSE(ranks.timed_out);
  ASSERT_EQ(ranks.exit_code, 0) << ranks.err;
  const std::string expected = testing::ReadFile(dir.Path("j1.json"));
  EXPECT_THAT(expected, HasSubstr("\"windows\""));
  EXPECT_EQ(testing::ReadFile(dir.Path("mpi.json")), expected);
}

TEST(IdentifyProfileMpi, ABadFreeNameIsReportedOnceAndNothingIsWritten) {
  const testing::TempDir dir("railid_profile_mpi");
  const std::string dataset = MakeDataset(dir);
  std::vector<std::string> args = Profile(dataset);
  args.insert(args.end(), {"--free", "s,nosuch", "--out", dir.Path("p.json")});
  const RunResult r = MpiProfile(args);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  std::size_t count = 0;
  for (std::size_t at = r.err.find("identify: error: ");
       at != std::string::npos;
       at = r.err.find("identify: error: ", at + 1))
    ++count;
  EXPECT_EQ(count, 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("nosuch"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("p.json")));
}

}  // namespace profile_mpi_test
}  // namespace railid
