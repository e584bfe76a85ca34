// The mutation test (a property test standing in for a fuzzer): specs derived from
// the corpus (tests/corpus/*.json) by deterministic random edits must each be accepted, or be
// refused with InputError and a single line; no other exception, no crash, no hang. A sample
// of them also runs through the binary, under a wall-clock and memory cap, where the only
// allowed outcomes are exit code 0, or exit code 2 with one line.
#include <gtest/gtest.h>
#include <dirent.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "catalog/failing_feedbacks.h"
#include "input/spec.h"
#include "test_support.h"

using namespace pbound;
using pbound::testing::line_count;
using pbound::testing::RunResult;
using pbound::testing::run_pbound;
using pbound::testing::source_path;
using pbound::testing::write_spec_file;

namespace {
constexpr unsigned kSeed = 20261213;

std::vector<std::string> corpus() {
  std::vector<std::string> out;
  const std::string dir = source_path("tests/corpus");
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".json") names.push_back(n);
    }
    ::closedir(d);
  }
  std::sort(names.begin(), names.end());  // deterministic order
  for (const auto& n : names) {
    std::ifstream in(dir + "/" + n);
    std::stringstream s;
    s << in.rdbuf();
    out.push_back(s.str());
  }
  return out;
}

// Replacement values: extremes, wrong types, malformed numbers, control characters.
const std::vector<std::string> kStrings = {
    "", "0", "-1", "1/0", "0/0", "1e300", "1e-300", "1e999999", std::string(320, '9'), "nan", "inf", "a\nb", "\x01",
    "1/3", "255/256", "383/256", "65/2", "33", "-0", "1e-297", "1e297", "2.5e2", " 1", "1/-2", "--1", "hermite",
    "piecewise", "paper_quartic", "integrator_chain", "skew_symmetric", "ssy_double_integrator", "oscillator_saturated"};
const std::vector<std::string> kLiterals = {"-1", "0", "1", "2", "17", "31", "33", "64", "65", "2147483648",
                                            "99999999999999999999", "1e400", "1.5", "true", "null", "[]", "{}",
                                            "\"3\"", "[1, 2]", "-0"};

std::size_t pick(std::mt19937& rng, std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

// Positions of string contents ("...") and of bare literals in s.
void tokens(const std::string& s, std::vector<std::pair<std::size_t, std::size_t>>& strs,
            std::vector<std::pair<std::size_t, std::size_t>>& lits) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"') {
      std::size_t j = i + 1;
      while (j < s.size() && s[j] != '"') j += s[j] == '\\' ? 2 : 1;
      if (j >= s.size()) return;
      strs.push_back({i + 1, j});
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-' || s[i] == 't' || s[i] == 'f') {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' || s[j] == '-' || s[j] == '+')) ++j;
      lits.push_back({i, j});
      i = j - 1;
    }
  }
}

std::string json_escape(const std::string& v) {
  std::string o;
  for (char c : v) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') { o += "\\n"; continue; }
    if (static_cast<unsigned char>(c) < 0x20) { o += "\\u0001"; continue; }
    o += c;
  }
  return o;
}

std::string mutate(std::string s, std::mt19937& rng) {
  const int edits = 1 + static_cast<int>(pick(rng, 3));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    std::vector<std::pair<std::size_t, std::size_t>> strs, lits;
    tokens(s, strs, lits);
    switch (pick(rng, 6)) {
      case 0:  // a string value or key replaced
        if (!strs.empty()) {
          auto [a, b] = strs[pick(rng, strs.size())];
          s = s.substr(0, a) + json_escape(kStrings[pick(rng, kStrings.size())]) + s.substr(b);
        }
        break;
      case 1:  // a literal replaced
        if (!lits.empty()) {
          auto [a, b] = lits[pick(rng, lits.size())];
          s = s.substr(0, a) + kLiterals[pick(rng, kLiterals.size())] + s.substr(b);
        }
        break;
      case 2: {  // a "key": value pair duplicated (when it is a simple one)
        if (strs.size() < 2) break;
        std::size_t k = pick(rng, strs.size() - 1);
        auto [a, b] = strs[k];
        auto [c, d] = strs[k + 1];
        if (s.find(':', b) == std::string::npos || s.find(':', b) > c) break;
        std::string pair = "\"" + s.substr(a, d - a) + "\", ";
        s.insert(a - 1, pair);
        break;
      }
      case 3: s.erase(pick(rng, s.size()), 1 + pick(rng, 3)); break;  // bytes deleted
      case 4: {  // a structural or control byte inserted
        const std::string chars = "{}[],:\"\\\n\x01 0-";
        s.insert(pick(rng, s.size()), 1, chars[pick(rng, chars.size())]);
        break;
      }
      case 5: s.resize(pick(rng, s.size())); break;  // truncated
    }
  }
  return s;
}

// What `pbound certify` and `measure` do with a spec before any expensive work.
void parse_as_the_cli_does(const std::string& path) {
  json spec = load_spec_file(path);
  std::string type = system_type(spec);
  if (type == "integrator_chain") parse_chain_problem(spec);
  else if (type == "skew_symmetric") parse_skew_problem(spec);
  else if (type == "ssy_double_integrator") parse_ssy_double_integrator(spec);
  else if (type == "oscillator_saturated") parse_oscillator_saturated(spec);
}
}  // namespace

TEST(SpecMutation, EveryMutatedSpecIsAcceptedOrRefusedWithOneLineInProcess) {
  auto seeds = corpus();
  ASSERT_GE(seeds.size(), 8u);
  std::mt19937 rng(kSeed);
  const int kMutants = 2500;
  int accepted = 0, refused = 0;
  const std::string path = write_spec_file("mutant", "");
  for (int i = 0; i < kMutants; ++i) {
    std::string text = mutate(seeds[static_cast<std::size_t>(i) % seeds.size()], rng);
    std::ofstream(path, std::ios::trunc) << text;
    try {
      parse_as_the_cli_does(path);
      ++accepted;
    } catch (const InputError& e) {
      std::string what = e.what();
      ASSERT_EQ(what.find('\n'), std::string::npos) << "mutant " << i << ": " << what.substr(0, 300);
      ASSERT_LT(what.size(), 1400u) << "mutant " << i;
      ++refused;
    } catch (const std::exception& e) {
      FAIL() << "mutant " << i << " escaped as " << e.what() << "\n" << text.substr(0, 600);
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(refused, kMutants / 2);
}

TEST(SpecMutation, MutatedSpecsThroughTheBinaryEndWithACheckedAnswerOrOneLine) {
  auto seeds = corpus();
  std::mt19937 rng(kSeed + 1);
  for (int i = 0; i < 24; ++i) {
    std::string text = mutate(seeds[static_cast<std::size_t>(i) % seeds.size()], rng);
    std::string path = write_spec_file("mutant_cli", text);
    // An answer's proof log must pass the checker; a refusal is one line.
    pbound::testing::expect_checked_answer_or_refusal(path, "mutant " + std::to_string(i) + ":\n" + text.substr(0, 600), 60, 6L << 20,
                                                      "--max-seconds 5");
  }
}
