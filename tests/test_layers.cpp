// The layout's rule (README, Layout): each folder of src/ is one layer, built as its own
// library, that includes and links only the layers below it (the table allowed() below, the one
// statement of the rule). The checker (src/check/) must never see certificate code, and the
// exact algebra (src/exact/) nothing of the project but itself, and of other libraries only
// GMP, CGAL and MPFR.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

// The libraries exact/ may use (header names and library files start so).
bool is_exact_third_party(const std::string& name) {
  for (const char* p : {"gmp", "libgmp", "mpfr", "libmpfr", "CGAL"})
    if (name.rfind(p, 0) == 0) return true;
  return false;
}

// One target of the build as CMake records it (build/layer-links.txt): its folder below src/
// ("-" for a target in no layer) and its direct links, targets and library files.
struct LinkedTarget {
  std::string name, layer;
  std::vector<std::string> links;
};

std::vector<LinkedTarget> linked_targets() {
  std::ifstream in(PBOUND_LAYER_LINKS);
  EXPECT_TRUE(in) << "cannot read " << PBOUND_LAYER_LINKS;
  std::vector<LinkedTarget> targets;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    LinkedTarget t;
    std::string links;
    fields >> t.name >> t.layer >> links;
    std::istringstream items(links);
    for (std::string item; std::getline(items, item, ';');)
      if (!item.empty()) t.links.push_back(item);
    targets.push_back(t);
  }
  return targets;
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

TEST(Layers, NoFileOfExactIncludesAnotherLibraryThanGmpCgalAndMpfr) {
  const fs::path exact = pbound::testing::source_path("src/exact");
  // <vector>, <cmath>: the standard library's headers have neither a folder nor an extension.
  const std::regex inc(R"re(^\s*#\s*include\s*<([^>]+)>)re");
  int includes = 0;
  for (const auto& e : fs::directory_iterator(exact)) {
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, inc)) continue;
      const std::string header = m[1];
      ++includes;
      const bool standard = header.find('/') == std::string::npos && header.find('.') == std::string::npos;
      EXPECT_TRUE(standard || is_exact_third_party(header)) << e.path().filename().string() << " includes <" << header << ">";
    }
  }
  EXPECT_GT(includes, 20);
}

TEST(Layers, EveryLibraryLinksOnlyTheLayersItMayInclude) {
  const auto targets = linked_targets();
  std::map<std::string, std::string> layer_of_target;
  for (const auto& t : targets) layer_of_target[t.name] = t.layer;
  for (const auto& t : targets) {
    if (t.layer == "-") continue;
    ASSERT_TRUE(allowed().count(t.layer)) << t.name << " is built from " << t.layer << ", which is not a layer";
    for (const auto& link : t.links) {
      const auto to = layer_of_target.find(link);
      if (to == layer_of_target.end()) continue;  // another library (GMP, nlohmann-json, ...)
      EXPECT_TRUE(to->second == t.layer || allowed().at(t.layer).count(to->second))
          << t.name << " (layer " << t.layer << ") links " << link << " (layer " << to->second << ")";
    }
  }
}

TEST(Layers, EveryLayerIsBuiltAsALibraryOfItsOwn) {
  std::set<std::string> built;
  for (const auto& t : linked_targets()) built.insert(t.layer);
  for (const auto& [layer, below] : allowed()) {
    if (layer == "distributed") continue;  // built only with MPI
    EXPECT_TRUE(built.count(layer)) << "no target is built from src/" << layer;
  }
}

TEST(Layers, TheExactLibrariesLinkNoOtherLibraryThanGmpCgalAndMpfr) {
  const auto targets = linked_targets();
  std::set<std::string> project;
  for (const auto& t : targets) project.insert(t.name);
  int exact_libraries = 0;
  for (const auto& t : targets) {
    if (t.layer != "exact") continue;
    ++exact_libraries;
    for (const auto& link : t.links) {
      if (project.count(link)) continue;
      const std::string file = fs::path(link).filename().string();
      EXPECT_TRUE(is_exact_third_party(file)) << t.name << " links " << link;
    }
  }
  EXPECT_GE(exact_libraries, 2);  // the exact core (the checker's) and the rest
}
