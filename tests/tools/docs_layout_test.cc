// SPDX-License-Identifier: MIT
// The README's layout table names every file in tools/, and every document
// that docs/ links to exists in the repository (issue 19: the reference
// notes were cited but missing).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "testing/test_util.h"

namespace railid {
namespace docs_layout_test {

namespace fs = std::filesystem;
using ::railid::testing::ReadFile;

const std::string kSourceDir = RAILID_SOURCE_DIR;

TEST(ReadmeLayout, TheToolsRowNamesEveryTool) {
  const std::string readme = ReadFile(kSourceDir + "/README.md");
  const std::size_t row = readme.find("\n| `tools/` |");
  ASSERT_NE(row, std::string::npos);
  const std::string line =
      readme.substr(row + 1, readme.find('\n', row + 1) - row - 1);
  int tools = 0;
  for (const fs::directory_entry& e :
       fs::directory_iterator(kSourceDir + "/tools")) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name[0] == '.') continue;
    ++tools;
    EXPECT_NE(line.find("`" + name + "`"), std::string::npos)
        << name << " is missing from the README's layout table";
  }
  EXPECT_GE(tools, 17);
}

TEST(DocsLinks, EveryLinkedDocumentExists) {
  const std::regex link(R"(\]\(([^)#:\s]+\.md)(#[^)]*)?\))");
  int links = 0;
  for (const fs::directory_entry& e :
       fs::recursive_directory_iterator(kSourceDir + "/docs")) {
    if (e.path().extension() != ".md") continue;
    const std::string text = ReadFile(e.path().string());
    for (std::sregex_iterator it(text.begin(), text.end(), link), end;
         it != end;
         ++it) {
      ++links;
      const fs::path target = e.path().parent_path() / (*it)[1].str();
      EXPECT_TRUE(fs::exists(target))
          << e.path() << " links to " << (*it)[1] << ", which does not exist";
    }
  }
  EXPECT_GT(links, 20);
  // The reference notes the docs cite are in the repository.
  EXPECT_TRUE(
      fs::exists(kSourceDir + "/docs/references/physics-references.md"));
  EXPECT_TRUE(fs::exists(kSourceDir + "/docs/references/root-finding.md"));
}

}  // namespace docs_layout_test
}  // namespace railid
