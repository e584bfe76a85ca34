// The layout's rule (README, Layout): each folder of src/ is one layer and includes only the
// layers below it. The checker (src/check/) must never see certificate code, and the exact
// algebra (src/exact/) nothing of the project but itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "test_support.h"

namespace fs = std::filesystem;

namespace {

// The layer of a path below src/ ("proof/format/fact.h" -> "proof/format").
std::string layer_of(const std::string& rel) {
  for (const char* two : {"proof/format", "proof/emit"})
    if (rel.rfind(two, 0) == 0) return two;
  return rel.substr(0, rel.find('/'));
}

// Which layers each layer may include (itself always).
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> a = {
      {"exact", {}},
      {"interval", {"exact"}},
      {"json", {"exact"}},
      {"certify", {"exact", "interval"}},
      {"numeric", {"exact", "interval", "certify"}},
      {"input", {"exact", "interval", "certify"}},
      {"catalog", {"exact", "interval", "certify", "numeric", "input"}},
      {"optimize", {"exact", "interval", "json", "certify", "numeric", "input", "catalog"}},
      {"proof/format", {"exact"}},
      {"proof/emit", {"exact", "interval", "json", "certify", "numeric", "input", "catalog", "optimize", "proof/format"}},
      {"check", {"exact", "proof/format"}},
      {"distributed", {"exact", "interval", "json", "certify", "numeric", "input", "catalog", "optimize"}},
      {"cli", {"exact", "interval", "json", "certify", "numeric", "input", "catalog", "optimize", "proof/format", "proof/emit", "check", "distributed"}},
      // The Python module: a front end beside the CLI, over the CLI's reports and computations.
      {"python", {"exact", "interval", "json", "certify", "numeric", "input", "catalog", "optimize", "proof/format", "proof/emit", "check", "cli"}},
  };
  return a;
}

}  // namespace

TEST(Layers, EveryIncludeOfTheProjectPointsToTheSameOrALowerLayer) {
  const fs::path src = pbound::testing::source_path("src");
  const std::regex inc(R"re(^\s*#\s*include\s*"([^"]+)")re");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), src).string();
    const std::string from = layer_of(rel);
    ASSERT_TRUE(allowed().count(from)) << rel << " is in a folder that is not a layer: " << from;
    std::ifstream in(e.path());
    std::string line;
    ++files;
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, inc)) continue;
      const std::string target = m[1];
      ASSERT_TRUE(fs::exists(src / target)) << rel << " includes " << target << ", which is not under src/";
      const std::string to = layer_of(target);
      EXPECT_TRUE(to == from || allowed().at(from).count(to)) << rel << " (layer " << from << ") includes " << target
                                                               << " (layer " << to << ")";
    }
  }
  EXPECT_GT(files, 40);
}
