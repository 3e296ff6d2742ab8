// SPDX-License-Identifier: MIT
// tools/fit_coverage with the real identify binary on a short record (2
// seeds, 1 s): the summary's structure, its numbers recomputed here from the
// per-seed results (coverage = count / N from the intervals and the truth,
// the Wilson interval in closed form, z mean and rms), the truth and the
// starting points from the parameter file, the same output for -j 1 and
// -j 2, no temporary files left, and bad options or inputs exit 2 without
// writing the summary.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "railid/io/params_json.h"
#include "testing/test_util.h"

extern char** environ;

namespace railid {
namespace fit_coverage_test {

using nlohmann::json;
using ::railid::testing::ReadFile;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kScript =
    std::string(RAILID_SOURCE_DIR) + "/tools/fit_coverage";
const std::vector<std::string> kFree = {"s", "k", "sH", "kH"};
// Printed with %.17g and parsed back: the same doubles.
constexpr double kRoundTripTolerance = 1e-15;
// Sums of a few terms recomputed here in another order [-].
constexpr double kSumTolerance = 1e-12;
// Two-sided 95 % normal quantile (Wilson interval).
constexpr double kZ95 = 1.959963984540054;

struct CoverageRun {
  int exit_code = -1;
  std::string err;
};

// Null-terminated pointers into `strings` (argv and envp of posix_spawn).
std::vector<char*> NullTerminated(std::vector<std::string>* strings) {
  std::vector<char*> out;
  for (std::string& s : *strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// /usr/bin/python3 tools/fit_coverage `args` with TMPDIR = `tmp`, stdout to
// /dev/null (the tests use --out), stderr captured.
CoverageRun RunCoverage(const std::vector<std::string>& args,
                        const std::string& tmp) {
  const TempDir capture("railid_cov_err");
  const std::string err_path = capture.Path("stderr");
  std::vector<std::string> command = {"/usr/bin/python3", kScript};
  command.insert(command.end(), args.begin(), args.end());
  std::vector<std::string> environment = {"TMPDIR=" + tmp};
  for (char** e = environ; *e != nullptr; ++e)
    if (std::string(*e).rfind("TMPDIR=", 0) != 0) environment.push_back(*e);
  const std::vector<char*> argv = NullTerminated(&command);
  const std::vector<char*> env = NullTerminated(&environment);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(
      &actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int spawned =
      posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  const bool ran = spawned == 0 && ::waitpid(pid, &status, 0) == pid;
  EXPECT_TRUE(ran) << "cannot run " << kScript;
  CoverageRun run;
  if (ran && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  if (ran && WIFSIGNALED(status)) run.exit_code = 128 + WTERMSIG(status);
  run.err = ReadFile(err_path);
  return run;
}

// A 1 s record at 2048 Hz (P1 band in) keeps each fit to a few seconds.
std::vector<std::string> ShortRecord(const std::string& out, int seeds) {
  return {"--identify",
          RAILID_IDENTIFY_PATH,
          "--seeds",
          std::to_string(seeds),
          "--duration",
          "1",
          "--out",
          out};
}

double Truth(const std::string& name) {
  // The script's defaults: the Manchester ballasted set with kH = 5e4.
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  if (name == "kH") return 5e4;
  return ParameterByIndex(p, ParameterIndex(name));
}

TEST(FitCoverage, SummaryAgreesWithThePerSeedResults) {
  constexpr int kSeeds = 2;
  const TempDir dir("railid_cov");
  const TempDir tmp("railid_cov_tmp");
  const std::string out = dir.Path("summary.json");
  std::vector<std::string> args = ShortRecord(out, kSeeds);
  args.insert(args.end(), {"-j", "2"});
  const CoverageRun run = RunCoverage(args, tmp.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (int seed = 1; seed <= kSeeds; ++seed)
    EXPECT_THAT(run.err,
                HasSubstr("seed " + std::to_string(seed) + "/" +
                          std::to_string(kSeeds) + " ok"));
  EXPECT_TRUE(tmp.Listing().empty()) << "temporary files left";
  const json summary = json::parse(ReadFile(out));
  EXPECT_EQ(summary.at("format"), "railid-fit-coverage/1");
  EXPECT_EQ(summary.at("failed_fits"), 0);
  ASSERT_EQ(summary.at("per_seed").size(), static_cast<std::size_t>(kSeeds));
  for (int s = 0; s < kSeeds; ++s)
    EXPECT_EQ(summary["per_seed"][s].at("seed"), s + 1);

  bool all_pass = true;
  for (std::size_t m = 0; m < kFree.size(); ++m) {
    const std::string& name = kFree[m];
    SCOPED_TRACE(name);
    const double truth = Truth(name);
    int covered = 0, z_count = 0;
    double z_sum = 0.0, z_square = 0.0;
    for (const json& seed : summary["per_seed"]) {
      ASSERT_EQ(seed.at("status"), "ok");
      const json& p = seed.at("parameters").at(name);
      EXPECT_NEAR(
          p.at("truth").get<double>() / truth, 1.0, kRoundTripTolerance);
      const double lo = p.at("ci95")[0], hi = p.at("ci95")[1];
      const double estimate = p.at("estimate");
      EXPECT_LT(lo, estimate);
      EXPECT_GT(hi, estimate);
      const bool in = lo <= truth && truth <= hi;
      EXPECT_EQ(p.at("covered").get<bool>(), in);
      covered += in ? 1 : 0;
      if (!p.at("std_error").is_null()) {
        const double z = (estimate - truth) / p["std_error"].get<double>();
        z_sum += z;
        z_square += z * z;
        ++z_count;
      }
      // Start: truth x 1.5 for even-indexed, / 1.5 for odd-indexed names.
      const double factor = m % 2 == 0 ? 1.5 : 1.0 / 1.5;
      const std::string start = seed.at("start");
      const std::string key = name + "=";
      std::size_t at = 0;
      for (std::size_t i = 0; i < m; ++i) at = start.find(',', at) + 1;
      ASSERT_EQ(start.compare(at, key.size(), key), 0) << start;
      EXPECT_NEAR(std::stod(start.substr(at + key.size())) / (truth * factor),
                  1.0,
                  kRoundTripTolerance);
    }
    const json& p = summary.at("parameters").at(name);
    const int n = kSeeds;
    EXPECT_EQ(p.at("covered"), covered);
    EXPECT_EQ(p.at("seeds"), n);
    const double fraction = static_cast<double>(covered) / n;
    EXPECT_DOUBLE_EQ(p.at("coverage").get<double>(), fraction);
    // Wilson (1927): (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n).
    const double z2 = kZ95 * kZ95;
    const double centre = (fraction + z2 / (2 * n)) / (1 + z2 / n);
    const double half =
        kZ95 * std::sqrt(fraction * (1 - fraction) / n + z2 / (4.0 * n * n)) /
        (1 + z2 / n);
    EXPECT_NEAR(p.at("coverage_wilson95")[0].get<double>(),
                std::max(0.0, centre - half),
                kSumTolerance);
    EXPECT_NEAR(p.at("coverage_wilson95")[1].get<double>(),
                std::min(1.0, centre + half),
                kSumTolerance);
    EXPECT_LE(p["coverage_wilson95"][0].get<double>(), fraction);
    EXPECT_GE(p["coverage_wilson95"][1].get<double>(), fraction);
    ASSERT_EQ(p.at("z_count"), z_count);
    ASSERT_GT(z_count, 0);
    EXPECT_NEAR(p.at("z_mean").get<double>(),
                z_sum / z_count,
                kSumTolerance * (1 + std::abs(z_sum / z_count)));
    EXPECT_NEAR(p.at("z_rms").get<double>(),
                std::sqrt(z_square / z_count),
                kSumTolerance * std::sqrt(z_square / z_count));
    const bool pass = fraction >= 0.90 && fraction <= 0.99;
    EXPECT_EQ(p.at("pass").get<bool>(), pass);
    all_pass = all_pass && pass;
  }
  EXPECT_EQ(summary.at("pass").get<bool>(), all_pass);

  // Deterministic: one job gives the same summary byte for byte.
  const std::string serial = dir.Path("serial.json");
  const CoverageRun again =
      RunCoverage(ShortRecord(serial, kSeeds), tmp.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(ReadFile(serial), ReadFile(out));
}

TEST(FitCoverage, BadOptionsExitTwoWithoutWriting) {
  const TempDir dir("railid_cov");
  const TempDir tmp("railid_cov_tmp");
  const std::string out = dir.Path("summary.json");
  std::vector<std::string> no_seeds = ShortRecord(out, 0);
  std::vector<std::string> bad_name = ShortRecord(out, 1);
  bad_name.insert(bad_name.end(), {"--free", "s,frob"});
  std::vector<std::string> no_binary = ShortRecord(out, 1);
  no_binary[1] = dir.Path("none");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {no_seeds, "--seeds"}, {bad_name, "frob"}, {no_binary, "--identify"}};
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(message);
    const CoverageRun run = RunCoverage(args, tmp.path());
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_THAT(run.err, HasSubstr(message));
    EXPECT_TRUE(dir.Listing().empty());
    EXPECT_TRUE(tmp.Listing().empty());
  }
}

}  // namespace fit_coverage_test
}  // namespace railid
