// SPDX-License-Identifier: MIT
// The batch library: the list is read and every input validated before any
// fit (errors name the list line or the dataset's JSON path), and a fit that
// stops at its iteration limit is a "not converged" result, not an error.
#include "railid/workflows/batch.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "railid/core/error.h"
#include "testing/batch_fixtures.h"
#include "testing/test_util.h"

namespace railid {
namespace batch_test {

using ::testing::HasSubstr;

TEST(PlanBatch, ReadsPathsRelativeToTheListSkippingCommentsAndBlanks) {
  const testing::TempDir dir("railid_batch");
  const std::string list = testing::WriteBatchCampaign(dir);
  const BatchPlan plan = PlanBatch(list, dir.Path("out"), {});
  ASSERT_EQ(plan.entries.size(), 3u);
  const std::vector<std::string> datasets = testing::BatchCampaignDatasets(dir);
  const int lines[] = {2, 4, 5};
  const char* outputs[] = {"a.fit.json", "b.fit.json", "c.fit.json"};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(plan.entries[k].dataset, datasets[k]);
    EXPECT_EQ(plan.entries[k].line, lines[k]);
    EXPECT_EQ(plan.entries[k].output, outputs[k]);
  }
  const BatchPlan copy = PlanBatch(list, dir.Path("out"), {"s=1e8"});
  const BatchPlan back = BatchPlanFromJson(BatchPlanToJson(copy));
  EXPECT_EQ(back.list_file, copy.list_file);
  EXPECT_EQ(back.out_dir, copy.out_dir);
  EXPECT_EQ(back.start, copy.start);
  ASSERT_EQ(back.entries.size(), 3u);
  EXPECT_EQ(back.entries[2].dataset, copy.entries[2].dataset);
  EXPECT_EQ(back.entries[2].line, 5);
  EXPECT_FALSE(std::filesystem::exists(dir.Path("out")));
}

TEST(PlanBatch, NamesTheListLineOfAMissingDataset) {
  const testing::TempDir dir("railid_batch");
  testing::WriteBatchCampaign(dir);
  const std::string list = dir.File("data/bad.txt", "a.json\n# x\nnope.json\n");
  const InputError e =
      testing::CatchInputError([&] { PlanBatch(list, dir.Path("out"), {}); });
  EXPECT_EQ(e.file(), list);
  EXPECT_EQ(e.where(), "line 3");
  EXPECT_THAT(e.detail(), HasSubstr("\"nope.json\""));
}

TEST(PlanBatch, NamesTheDatasetFileAndJsonPathOfABadDataset) {
  const testing::TempDir dir("railid_batch");
  testing::WriteBatchCampaign(dir);
  const std::string bad = dir.File(
      "data/bad.json",
      "{\"format\": \"railid-dataset/1\", \"params\": {}, \"record\": {}}\n");
  const std::string list = dir.File("data/bad.txt", "a.json\nbad.json\n");
  const InputError e =
      testing::CatchInputError([&] { PlanBatch(list, dir.Path("out"), {}); });
  EXPECT_EQ(e.file(), bad);
  EXPECT_THAT(e.where(), ::testing::StartsWith("/"));
  EXPECT_THAT(e.detail(), HasSubstr("(dataset on line 2 of " + list + ")"));
}

TEST(PlanBatch, RejectsDuplicateStemsEmptyListsAndOutputsOverInputs) {
  const testing::TempDir dir("railid_batch");
  testing::WriteBatchCampaign(dir);
  std::filesystem::create_directories(dir.Path("data/other"));
  std::filesystem::copy_file(dir.Path("data/a.json"),
                             dir.Path("data/other/a.json"));
  const std::string twice =
      dir.File("data/twice.txt", "a.json\nother/a.json\n");
  InputError e =
      testing::CatchInputError([&] { PlanBatch(twice, dir.Path("out"), {}); });
  EXPECT_EQ(e.where(), "line 2");
  EXPECT_THAT(e.detail(), HasSubstr("line 1"));

  const std::string empty = dir.File("data/empty.txt", "# nothing\n\n");
  e = testing::CatchInputError([&] { PlanBatch(empty, dir.Path("out"), {}); });
  EXPECT_EQ(e.file(), empty);
  EXPECT_THAT(e.detail(), HasSubstr("no datasets"));

  // out/batch.json would replace the dataset listed as out/batch.json.
  std::filesystem::create_directories(dir.Path("out"));
  std::filesystem::copy_file(dir.Path("data/a.json"),
                             dir.Path("out/batch.json"));
  const std::string over = dir.File("data/over.txt", "../out/batch.json\n");
  e = testing::CatchInputError([&] { PlanBatch(over, dir.Path("out"), {}); });
  EXPECT_EQ(e.where(), "out_dir");  // the argument; the CLI names --out

  e = testing::CatchInputError(
      [&] { PlanBatch(dir.Path("data/missing.txt"), dir.Path("out"), {}); });
  EXPECT_EQ(e.file(), dir.Path("data/missing.txt"));
}

TEST(Batch, AFitStoppedByItsIterationLimitIsReportedNotThrown) {
  const testing::TempDir dir("railid_batch");
  const BatchPlan plan =
      PlanBatch(testing::WriteBatchCampaign(dir), dir.Path("out"), {"s=3e8"});
  FitOptions options;
  options.method = FitMethod::kLocal;
  options.max_iterations = 1;  // far from the truth: cannot converge in one
  options.seed = 7;
  const std::vector<std::string> fits = {FitBatchEntry(plan, 0, options)};
  BatchPlan first = plan;
  first.entries.resize(1);
  const nlohmann::ordered_json summary =
      BatchSummaryToJson(first, fits, options.seed);
  EXPECT_EQ(summary["format"], "railid-batch/1");
  EXPECT_EQ(summary["count"], 1);
  EXPECT_EQ(summary["converged"], 0);
  // One iteration from 3x the truth explains nothing: not a result.
  EXPECT_EQ(summary["not_explained"], 1);
  const nlohmann::ordered_json& d = summary["datasets"][0];
  EXPECT_EQ(d["status"], "not converged");
  EXPECT_EQ(d["verdict"], "not explained");
  EXPECT_THAT(d["termination"].get<std::string>(),
              ::testing::StartsWith("NO_CONVERGENCE"));
  EXPECT_EQ(d["seed"], 7);
  EXPECT_EQ(d["output"], "a.fit.json");
  EXPECT_EQ(d["line"], 2);
  WriteBatch(first, fits, summary);
  EXPECT_EQ(testing::ReadFile(dir.Path("out/a.fit.json")), fits[0]);
  EXPECT_EQ(testing::ReadFile(dir.Path("out/batch.json")),
            summary.dump(2) + "\n");
}

TEST(Batch, StatusFollowsCeresTerminationType) {
  const auto status = [](const std::string& termination) {
    return std::string(ToString(BatchStatusOfTermination(termination)));
  };
  EXPECT_EQ(status("CONVERGENCE: Function tolerance reached."), "converged");
  EXPECT_EQ(status("NO_CONVERGENCE: Maximum number of iterations reached."),
            "not converged");
  EXPECT_EQ(status("FAILURE: Residual and Jacobian evaluation failed."),
            "failed");
  EXPECT_EQ(status(""), "failed");
}

}  // namespace batch_test
}  // namespace railid
