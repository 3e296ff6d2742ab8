// SPDX-License-Identifier: MIT
// Atomic output: complete contents or nothing, no temporary left behind on
// success or failure, and inputs are never overwritten.
#include "railid/io/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "railid/core/error.h"
#include "testing/test_util.h"

namespace railid {
namespace atomic_file_test {

namespace fs = std::filesystem;
using ::railid::testing::CatchInputError;
using ::railid::testing::ReadFile;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

class AtomicFileTest : public ::testing::Test {
 protected:
  const TempDir dir_{"railid_atomic"};
};

TEST_F(AtomicFileTest, WritesANewFileAndLeavesNoTemporary) {
  const std::string path = dir_.Path("out.json");
  WriteFileAtomically(path, "{\"a\": 1}\n");
  EXPECT_EQ(ReadFile(path), "{\"a\": 1}\n");
  EXPECT_EQ(dir_.Listing(), (std::set<std::string>{"out.json"}));
}

TEST_F(AtomicFileTest, WritesLargeAndEmptyContentsCompletely) {
  const std::string big(8 << 20, 'x');
  WriteFileAtomically(dir_.Path("big"), big);
  EXPECT_EQ(ReadFile(dir_.Path("big")), big);
  WriteFileAtomically(dir_.Path("empty"), "");
  EXPECT_TRUE(fs::exists(dir_.Path("empty")));
  EXPECT_EQ(fs::file_size(dir_.Path("empty")), 0u);
}

TEST_F(AtomicFileTest, ReplacesAnExistingFileKeepingItsPermissions) {
  const std::string path =
      dir_.File("out.json", "old contents that are longer than the new ones");
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  WriteFileAtomically(path, "new");
  EXPECT_EQ(ReadFile(path), "new");
  struct stat st;
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(dir_.Listing(), (std::set<std::string>{"out.json"}));
}

TEST_F(AtomicFileTest, RelativeFileNameUsesTheCurrentFolder) {
  const fs::path previous = fs::current_path();
  fs::current_path(dir_.path());
  WriteFileAtomically("relative.json", "r");
  fs::current_path(previous);
  EXPECT_EQ(ReadFile(dir_.Path("relative.json")), "r");
  EXPECT_EQ(dir_.Listing(), (std::set<std::string>{"relative.json"}));
}

TEST_F(AtomicFileTest, MissingFolderIsAnInputErrorNamingThePath) {
  const std::string path = dir_.Path("no/such/folder/out.json");
  const InputError e = CatchInputError([&] { WriteFileAtomically(path, "x"); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.detail(), HasSubstr("No such file or directory"));
  EXPECT_TRUE(dir_.Listing().empty());
}

TEST_F(AtomicFileTest, FolderAsTargetFailsAndRemovesTheTemporary) {
  const std::string path = dir_.Path("folder");
  fs::create_directory(path);
  dir_.File("folder/keep", "k");
  const InputError e = CatchInputError([&] { WriteFileAtomically(path, "x"); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.detail(), HasSubstr("cannot replace the file"));
  EXPECT_EQ(dir_.Listing(), (std::set<std::string>{"folder"}));
  EXPECT_EQ(ReadFile(dir_.Path("folder/keep")), "k");
}

TEST_F(AtomicFileTest, PathWithoutFileNameIsRejected) {
  EXPECT_THAT(CatchInputError([&] {
                WriteFileAtomically(dir_.path() + "/", "x");
              }).detail(),
              HasSubstr("expected the name of a file"));
  EXPECT_THROW(WriteFileAtomically("", "x"), InputError);
}

TEST_F(AtomicFileTest, UnwritableFolderIsAnInputError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  fs::create_directory(dir_.Path("ro"));
  ASSERT_EQ(::chmod(dir_.Path("ro").c_str(), 0555), 0);
  const InputError e = CatchInputError(
      [&] { WriteFileAtomically(dir_.Path("ro/out.json"), "x"); });
  ::chmod(dir_.Path("ro").c_str(), 0755);
  EXPECT_THAT(e.detail(), HasSubstr("Permission denied"));
}

TEST_F(AtomicFileTest, RefusesToOverwriteAnInputUnderAnySpelling) {
  const std::string input = dir_.File("params.json", "{}");
  fs::create_directory(dir_.Path("sub"));
  fs::create_symlink(input, dir_.Path("link.json"));
  fs::create_hard_link(input, dir_.Path("hard.json"));
  for (const std::string& output : {input,
                                    dir_.path() + "/./params.json",
                                    dir_.Path("sub/../params.json"),
                                    dir_.Path("link.json"),
                                    dir_.Path("hard.json")}) {
    SCOPED_TRACE(output);
    const InputError e = CatchInputError(
        [&] { CheckOutputIsNotAnInput(output, {input}, "--out"); });
    EXPECT_EQ(e.file(), output);
    EXPECT_EQ(e.where(), "--out");
    EXPECT_THAT(e.detail(),
                HasSubstr("refusing to overwrite input file " + input));
  }
  EXPECT_EQ(ReadFile(input), "{}");
}

TEST_F(AtomicFileTest, AcceptsOutputsThatAreNotInputs) {
  const std::string input = dir_.File("params.json", "{}");
  dir_.File("other.json", "{}");
  CheckOutputIsNotAnInput(dir_.Path("other.json"), {input}, "--out");
  CheckOutputIsNotAnInput(dir_.Path("new.json"), {input}, "--out");
  CheckOutputIsNotAnInput(dir_.Path("no/such/folder/x.json"), {input}, "--out");
  CheckOutputIsNotAnInput(dir_.Path("new.json"), {}, "--out");
}

TEST_F(AtomicFileTest, ComparesPathsWhenFilesDoNotExistYet) {
  // E.g. an input that failed to load: the same spelling-independent path.
  EXPECT_THROW(CheckOutputIsNotAnInput(
                   dir_.Path("sub/../x.json"), {dir_.Path("x.json")}, "--out"),
               InputError);
  const fs::path previous = fs::current_path();
  fs::current_path(dir_.path());
  EXPECT_THROW(
      CheckOutputIsNotAnInput("x.json", {dir_.Path("x.json")}, "--out"),
      InputError);
  fs::current_path(previous);
}

}  // namespace atomic_file_test
}  // namespace railid
