// The documented data (docs/output-format.md, docs/schemas/): every example and corpus spec
// matches the spec schema, and every --json output of every command on every example matches
// that command's schema (validated by python3-jsonschema, tests/validate_json.py) and the
// naming rule (exact values as "p/q" with K_float beside them, checked exactly here).
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "json/exact_field.h"
#include "test_support.h"
#include "exact/rational_convert.h"

using nlohmann::json;
using pbound::Rational;
using pbound::Rounding;
using pbound::testing::source_path;
namespace fs = std::filesystem;

namespace {

struct RunOutput {
  int exit_code;
  std::string out_path;
};

std::string scratch_dir() {
  fs::path d = fs::path(::testing::TempDir()) / ("pbound_schemas_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

// pbound ARGS with stdout to a file of its own (stderr apart), in the scratch folder.
RunOutput run_to_file(const std::string& args, const std::string& name) {
  const std::string out = scratch_dir() + "/" + name + ".json";
  const std::string cmd = "timeout 120 " + std::string(PBOUND_BINARY) + " " + args + " > " + out + " 2> " + out + ".err";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::vector<std::string> example_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(source_path("examples")))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool has_no_certificate(const std::string& example) {
  return example == "ssy_double_integrator" || example == "oscillator_saturated";
}

// Validates the files against docs/schemas/SCHEMA; the validator's lines on failure.
void expect_valid(const std::string& schema, const std::vector<std::string>& files) {
  ASSERT_FALSE(files.empty()) << schema;
  std::string cmd = std::string(PBOUND_PYTHON3) + " " + source_path("tests/validate_json.py") + " " + source_path("docs/schemas") +
                    " " + schema;
  for (const auto& f : files) cmd += " " + f;
  const std::string report = scratch_dir() + "/validator.txt";
  const int status = std::system((cmd + " > " + report + " 2>&1").c_str());
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << schema << ":\n" << text.str().substr(0, 4000);
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// --- the naming rule, exactly -------------------------------------------------------------

const std::regex kExact("^-?[0-9]+(/[0-9]+)?$");
const std::regex kDecimalText("^[-+]?[0-9]*\\.[0-9]+([eE][-+]?[0-9]+)?$|^[-+]?[0-9]+[eE][-+]?[0-9]+$");

// The float must be a faithful rounding of the exact value (the double below or above it), and
// on the given side when the key names a bound.
void expect_float_of(const json& exact, const json& fl, Rounding side, const std::string& where) {
  if (exact.is_array()) {
    ASSERT_TRUE(fl.is_array() && fl.size() == exact.size()) << where << ": the float has another shape";
    const bool interval = side == Rounding::Nearest && exact.size() == 2 && where.find("interval") != std::string::npos;
    for (std::size_t i = 0; i < exact.size(); ++i)
      expect_float_of(exact[i], fl[i], interval ? (i == 0 ? Rounding::Down : Rounding::Up) : side, where + "[" + std::to_string(i) + "]");
    return;
  }
  if (exact.is_null()) {
    EXPECT_TRUE(fl.is_null()) << where;
    return;
  }
  ASSERT_TRUE(exact.is_string() && std::regex_match(exact.get<std::string>(), kExact)) << where << ": " << exact.dump();
  const Rational q = pbound::parse_rational(exact.get<std::string>());
  const double down = pbound::rounded_double(q, Rounding::Down), up = pbound::rounded_double(q, Rounding::Up);
  if (fl.is_null()) {
    EXPECT_FALSE(std::isfinite(up) && std::isfinite(down)) << where << ": null float for a value within the doubles";
    return;
  }
  ASSERT_TRUE(fl.is_number()) << where << ": " << fl.dump();
  const double d = fl.get<double>();
  EXPECT_TRUE(d == down || d == up) << where << ": " << d << " is not a rounding of " << exact.get<std::string>();
  if (side == Rounding::Up) {
    EXPECT_EQ(d, up) << where << ": an upper bound's float must be rounded up";
  } else if (side == Rounding::Down) {
    EXPECT_EQ(d, down) << where << ": a lower bound's float must be rounded down";
  }
}

// Keys whose values are bounds or certified gains: their floats must stay on the safe side
// (tune's certified gain, not the refuted one beside it).
Rounding side_of(const std::string& key, const std::string& command, const std::string& where) {
  static const std::set<std::string> up = {"upper", "certified", "lambda_min", "recursion_lambda", "c0_upper", "c0_power", "coefficients"};
  static const std::set<std::string> down = {"lower", "beta_max", "hemisphere_beta"};
  const bool tuned_gain = command == "tune" && where.find(".refuted") == std::string::npos;
  if (up.count(key) || (key == "lambda" && tuned_gain)) return Rounding::Up;
  if (down.count(key) || (key == "beta" && tuned_gain)) return Rounding::Down;
  return Rounding::Nearest;
}

bool holds_numeric_text(const json& v) {
  if (v.is_array()) {
    for (const auto& x : v)
      if (holds_numeric_text(x)) return true;
    return false;
  }
  return v.is_string() && (std::regex_match(v.get<std::string>(), kExact) || std::regex_match(v.get<std::string>(), kDecimalText));
}

void expect_naming_rule(const json& j, const std::string& command, const std::string& where) {
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) expect_naming_rule(j[i], command, where + "[" + std::to_string(i) + "]");
    return;
  }
  if (!j.is_object()) return;
  const std::string suffix = pbound::kFloatSuffix;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    const std::string at = where + "." + key;
    const bool is_float = key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (is_float) {
      const std::string base = key.substr(0, key.size() - suffix.size());
      ASSERT_TRUE(j.contains(base)) << at << " has no exact value " << base << " beside it";
      expect_float_of(j[base], it.value(), side_of(base, command, where), at);
    } else if (holds_numeric_text(it.value())) {
      EXPECT_TRUE(j.contains(key + suffix)) << at << " is a number written as text without " << key << suffix << ": "
                                            << it.value().dump().substr(0, 80);
    } else {
      expect_naming_rule(it.value(), command, at);
    }
  }
}

// Runs `command` with each variant of options on every example; returns the outputs written.
// A refusal (exit 2) is allowed only where documented: no certificate for the paper's failing
// feedbacks.
std::vector<std::string> outputs_of(const std::string& command, const std::vector<std::string>& variants) {
  std::vector<std::string> files;
  for (const auto& ex : example_names())
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const std::string args = command + " " + source_path("examples/" + ex + ".json") + " " + variants[v] + " --json";
      RunOutput r = run_to_file(args, ex + "." + command + std::to_string(v));
      const bool may_refuse = has_no_certificate(ex) && (command == "certify" || command == "tune");
      if (r.exit_code == 2 && may_refuse) continue;
      EXPECT_EQ(r.exit_code, 0) << args;
      if (r.exit_code == 0) files.push_back(r.out_path);
    }
  return files;
}

void expect_documented(const std::string& command, const std::vector<std::string>& files) {
  expect_valid(command + ".schema.json", files);
  for (const auto& f : files) expect_naming_rule(read_json(f), command, fs::path(f).filename().string());
}

}  // namespace

TEST(JsonSchemas, EveryExampleAndCorpusSpecMatchesTheSpecSchema) {
  std::vector<std::string> specs;
  for (const char* dir : {"examples", "tests/corpus", "tests/data"})
    for (const auto& e : fs::directory_iterator(source_path(dir)))
      if (e.path().extension() == ".json") specs.push_back(e.path().string());
  EXPECT_GE(specs.size(), 20u);
  expect_valid("spec.schema.json", specs);
}

TEST(JsonSchemas, CertifyOutputOfEveryExampleMatchesItsSchemaAndTheNamingRule) {
  std::vector<std::string> files = outputs_of("certify", {"", "--tight --gap 0.3 --max-boxes 3000"});
  EXPECT_EQ(files.size(), 2 * (example_names().size() - 2));  // all but the two failing feedbacks
  expect_documented("certify", files);
}

TEST(JsonSchemas, TuneOutputOfEveryExampleMatchesItsSchemaAndTheNamingRule) {
  std::vector<std::string> files = outputs_of("tune", {"", "--tight --gap 0.3 --max-boxes 3000 --bracket 0.3"});
  EXPECT_EQ(files.size(), 2 * (example_names().size() - 2));
  RunOutput mu = run_to_file("tune " + source_path("examples/triple_integrator.json") +
                           " --tight --free mu_max --candidates 2 --gap 0.3 --max-boxes 3000 --json",
                       "tune_mu");
  ASSERT_EQ(mu.exit_code, 0);
  files.push_back(mu.out_path);
  expect_documented("tune", files);
}

// Design files are specs: what tune -o and certify -o write matches the spec schema.
TEST(JsonSchemas, DesignFilesMatchTheSpecSchema) {
  std::vector<std::string> files;
  for (auto [args, name] : {std::pair<std::string, std::string>{"tune " + source_path("examples/harmonic_oscillator.json") + " --tight", "osc"},
                            {"certify " + source_path("examples/triple_integrator.json"), "chain"},
                            {"certify " + source_path("examples/lti_oscillator_rotated.json") + " --tight --gap 0.05", "lti"}}) {
    const std::string design = scratch_dir() + "/design_" + name + ".json";
    RunOutput r = run_to_file(args + " -o " + design, "design_run_" + name);
    EXPECT_EQ(r.exit_code, 0) << args;
    files.push_back(design);
  }
  expect_valid("spec.schema.json", files);
}

TEST(JsonSchemas, MeasureOutputOfEveryExampleMatchesItsSchemaAndTheNamingRule) {
  std::vector<std::string> files = outputs_of("measure", {"--max-evals 300"});
  EXPECT_EQ(files.size(), example_names().size());
  expect_documented("measure", files);
}

TEST(JsonSchemas, SimulateOutputOfEveryExampleMatchesItsSchemaAndTheNamingRule) {
  std::vector<std::string> files = outputs_of("simulate", {"--t-end 5"});
  EXPECT_GE(files.size(), example_names().size() - 2);
  expect_documented("simulate", files);
}

// check's claims are the proof log's own data (exact strings, no floats): schema only.
TEST(JsonSchemas, CheckOutputOfEveryExamplesLogMatchesItsSchema) {
  std::vector<std::string> files;
  // Every honest log (and the shards together) is accepted, exit 0; the tampered one fails, 1.
  auto check = [&](const std::string& logs, const std::string& name, int exit_code = 0) {
    RunOutput r = run_to_file("check " + logs + " --json", name);
    EXPECT_EQ(r.exit_code, exit_code) << logs;
    files.push_back(r.out_path);
  };
  const std::string dir = scratch_dir();
  for (const auto& ex : example_names()) {
    if (has_no_certificate(ex)) continue;
    const std::string log = dir + "/" + ex + ".jsonl";
    ASSERT_EQ(run_to_file("certify " + source_path("examples/" + ex + ".json") + " --proof-log " + log, ex + ".log").exit_code, 0);
    check(log, ex + ".check");
  }
  // Tight logs of a chain and of a skew system, two shards of one problem, and a tampered log.
  const std::string chain = source_path("examples/triple_integrator.json"), skew = source_path("examples/harmonic_oscillator.json");
  ASSERT_EQ(run_to_file("certify " + skew + " --tight --proof-log " + dir + "/skew_tight.jsonl", "skew_tight").exit_code, 0);
  check(dir + "/skew_tight.jsonl", "skew_tight.check");
  for (const char* k : {"1", "2"})
    ASSERT_EQ(run_to_file("certify " + chain + " --tight --gap 0.3 --shard " + std::string(k) + "/2 --proof-log " + dir + "/shard" + k +
                              ".jsonl",
                          std::string("shard") + k)
                  .exit_code,
              0);
  check(dir + "/shard1.jsonl " + dir + "/shard2.jsonl", "shards.check");
  {
    std::ifstream in(dir + "/triple_integrator.jsonl");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    json last = json::parse(lines.back());
    last["data"]["holds"] = !last["data"]["holds"].get<bool>();
    lines.back() = last.dump();
    std::ofstream out(dir + "/tampered.jsonl");
    for (const auto& l : lines) out << l << "\n";
  }
  check(dir + "/tampered.jsonl", "tampered.check", 1);
  EXPECT_EQ(read_json(files.back())["status"], "FAILED");
  expect_valid("check.schema.json", files);
}

// The schemas are not vacuous: each refuses an output or a spec changed in a way it describes.
TEST(JsonSchemas, TheSchemasRefuseWhatTheyDoNotDescribe) {
  RunOutput cert = run_to_file("certify " + source_path("examples/triple_integrator.json") + " --json", "refuse_base");
  ASSERT_EQ(cert.exit_code, 0);
  const json good = read_json(cert.out_path);
  std::vector<json> bad(4, good);
  bad[0]["undocumented"] = 1;
  bad[1].erase("lambda_min");
  bad[2]["bounds"][0]["value"] = "1.2318";  // a rounded decimal where an exact value belongs
  bad[3]["status"] = "PROBABLY";
  json spec = read_json(source_path("examples/triple_integrator.json"));
  std::vector<json> bad_specs(3, spec);
  bad_specs[0]["saturaton"] = bad_specs[0]["saturation"];
  bad_specs[1]["p"] = "2";
  bad_specs[2]["R"][0] = "two";
  // The validator's exit status: 0 valid, 1 refused (2: it could not run, which neither is).
  auto validate = [&](const std::string& schema, const json& j, const std::string& name) {
    const std::string path = scratch_dir() + "/" + name + ".json";
    std::ofstream(path) << j.dump();
    const std::string cmd = std::string(PBOUND_PYTHON3) + " " + source_path("tests/validate_json.py") + " " +
                            source_path("docs/schemas") + " " + schema + " " + path + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  for (std::size_t i = 0; i < bad.size(); ++i) EXPECT_EQ(validate("certify.schema.json", bad[i], "bad" + std::to_string(i)), 1) << i;
  for (std::size_t i = 0; i < bad_specs.size(); ++i)
    EXPECT_EQ(validate("spec.schema.json", bad_specs[i], "bad_spec" + std::to_string(i)), 1) << i;
  EXPECT_EQ(validate("certify.schema.json", good, "good"), 0);
}

// The naming-rule check itself can fail: a rounded decimal as text, an upper bound whose float
// is rounded down, a float without its exact value.
namespace {
json g_violation;
}
TEST(JsonSchemas, TheNamingRuleCheckCatchesEachKindOfViolation) {
  g_violation = {{"ratio", "1.03"}};
  EXPECT_NONFATAL_FAILURE(expect_naming_rule(g_violation, "measure", ""), "number written as text");
  g_violation = {{"upper", "1/3"}, {"upper_float", pbound::rounded_double(Rational(1, 3), Rounding::Down)}};
  EXPECT_NONFATAL_FAILURE(expect_naming_rule(g_violation, "certify", ""), "rounded up");
  g_violation = {{"gap_float", 0.5}};
  EXPECT_FATAL_FAILURE(expect_naming_rule(g_violation, "certify", ""), "no exact value");
  g_violation = {{"upper", "1/3"}, {"upper_float", pbound::rounded_double(Rational(1, 3), Rounding::Up)}};
  expect_naming_rule(g_violation, "certify", "");
}
