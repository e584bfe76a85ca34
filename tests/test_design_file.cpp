// Design files: tune -o and certify -o write the spec at the designed gain with the certificate
// that holds it; every command takes one as a spec; simulate, report and export prove its
// certificate again (never trusting the record), say which one they show, and check a named
// proof log against its SHA-256. Also the optional units of a spec.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "optimize/certified_loop.h"
#include "input/design_spec.h"
#include "input/sha256.h"
#include "input/spec.h"
#include "input/spec_json.h"
#include "input/units.h"
#include "test_support.h"

namespace pbound {
namespace {

namespace fs = std::filesystem;
using testing::run_pbound;
using testing::source_path;

fs::path scratch(const std::string& name) { return testing::scratch_dir("design_" + name); }

std::string read_text(const fs::path& p) { return testing::read_text_file(p.string()); }

TEST(Sha256, MatchesTheFipsExamples) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// The oscillator tunes in about a second: the design's gain is the tuned beta, its certificate
// the tight one, and each command shows that certificate, proven again with the same bounds.
TEST(DesignFile, TuneWritesADesignEveryCommandTakesAndProvesAgain) {
  fs::path dir = scratch("tune");
  const std::string design = (dir / "osc.json").string();
  auto t = run_pbound("tune " + source_path("examples/harmonic_oscillator.json") + " --tight -o " + design, 120);
  ASSERT_EQ(t.exit_code, 0) << t.out;
  json d = load_spec_file(design);
  std::optional<DesignRecord> rec = parse_design(d);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->certificate, "tight");
  EXPECT_EQ(rec->gain_name, "beta");
  ASSERT_EQ(rec->orders.size(), 2u);
  for (const auto& o : rec->orders) EXPECT_EQ(o.status, "CERTIFIED");
  // The tuned beta is above the hemisphere certificate's and the refuted one above it.
  EXPECT_GT(rec->gain, Rational(386558700103, 1000000000000));
  ASSERT_TRUE(d["design"]["refuted"].is_object());
  EXPECT_GT(parse_exact(d["design"]["refuted"]["beta"], "refuted"), rec->gain);

  // Proven again in process with the recorded options: the same bounds, exactly.
  CertifiedLoop c = certified_loop(d, "", "");
  TightRequest req;
  req.bnb.gap = rec->gap;
  req.bnb.max_boxes = rec->max_boxes;
  add_tight(c, req);
  for (const auto& o : rec->orders) EXPECT_EQ(c.orders.at(o.order).upper, o.upper) << "order " << o.order;

  auto cert = run_pbound("certify " + design, 60);
  EXPECT_EQ(cert.exit_code, 0) << cert.out;
  auto sim = run_pbound("simulate " + design, 120);
  ASSERT_EQ(sim.exit_code, 0) << sim.out;
  EXPECT_NE(sim.out.find("certificate: tight"), std::string::npos) << sim.out;
  EXPECT_NE(sim.out.find("the same bounds as the design records"), std::string::npos) << sim.out;
  auto exp = run_pbound("export " + design + " --lang c -o " + (dir / "osc.h").string(), 120);
  ASSERT_EQ(exp.exit_code, 0) << exp.out;
  EXPECT_NE(read_text(dir / "osc.h").find("#define OSC_CERTIFICATE \"tight\""), std::string::npos);
  // A gain given on the command line is not the design's: its certificate does not apply.
  auto other = run_pbound("simulate " + design + " --beta 1/5", 60);
  ASSERT_EQ(other.exit_code, 0) << other.out;
  EXPECT_NE(other.out.find("is for beta = " + exact_string(rec->gain) + ", not the given one"), std::string::npos) << other.out;
  fs::remove_all(dir);
}

TEST(DesignFile, AProofLogIsBoundByItsSha256) {
  fs::path dir = scratch("log");
  const std::string design = (dir / "d.json").string(), log = (dir / "d.jsonl").string();
  auto r = run_pbound("certify " + source_path("examples/harmonic_oscillator.json") + " --tight --proof-log " + log + " -o " + design, 120);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  json d = load_spec_file(design);
  EXPECT_EQ(d["design"]["proof_log"]["path"], "d.jsonl");  // relative to the design: they move together
  EXPECT_EQ(d["design"]["proof_log"]["sha256"], sha256_hex(read_text(log)));
  auto ok = run_pbound("simulate " + design, 60);
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_NE(ok.out.find("matches the recorded SHA-256"), std::string::npos) << ok.out;
  std::ofstream(log, std::ios::app) << "\n";
  auto changed = run_pbound("simulate " + design, 60);
  EXPECT_EQ(changed.exit_code, 0);
  EXPECT_NE(changed.out.find("has changed since (SHA-256 differs)"), std::string::npos) << changed.out;
  fs::remove_all(dir);
}

TEST(DesignFile, AnEditedOrMalformedDesignIsRefusedWithOneLine) {
  fs::path dir = scratch("bad");
  const std::string design = (dir / "d.json").string();
  ASSERT_EQ(run_pbound("certify " + source_path("examples/triple_integrator.json") + " -o " + design, 60).exit_code, 0);
  json d = load_spec_file(design);
  ASSERT_EQ(d["design"]["certificate"], "recursion");
  auto refused = [&](json bad, const std::string& field) {
    std::string p = (dir / "bad.json").string();
    std::ofstream(p) << with_literals_as_strings(bad).dump();
    for (std::string cmd : {std::string("certify "), std::string("simulate "), "export --lang c -o " + (dir / "x.h").string() + " "}) {
      auto r = run_pbound(cmd + p, 60);
      EXPECT_EQ(r.exit_code, 2) << cmd << field << ": " << r.out;
      EXPECT_EQ(testing::line_count(r.out), 1) << r.out;
      EXPECT_NE(r.out.find(field), std::string::npos) << r.out;
    }
  };
  json edited = d;
  edited["lambda"] = "7";  // the record is for the old gain
  refused(edited, "design.lambda");
  json unknown = d;
  unknown["design"]["certifcate"] = "tight";
  refused(unknown, "design.certifcate");
  json kind = d;
  kind["design"]["certificate"] = "trust me";
  refused(kind, "design.certificate");
  json hash = d;
  hash["design"]["proof_log"] = {{"path", "x.jsonl"}, {"sha256", "abc"}};
  refused(hash, "design.proof_log.sha256");
  fs::remove_all(dir);
}

TEST(DesignFile, ARecordThatDiffersFromTheProofIsSaidAndTheProofIsUsed) {
  fs::path dir = scratch("stale");
  const std::string design = (dir / "d.json").string();
  ASSERT_EQ(run_pbound("certify " + source_path("examples/triple_integrator.json") + " -o " + design, 60).exit_code, 0);
  json d = load_spec_file(design);
  d["design"]["orders"][2]["upper"] = "1";  // a claim the recursion does not make
  std::ofstream(dir / "e.json") << with_literals_as_strings(d).dump();
  auto r = run_pbound("simulate " + (dir / "e.json").string(), 60);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("differs from the design's record: order 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("59.4531"), std::string::npos) << "the bound shown is the one proven now";
  fs::remove_all(dir);
}

TEST(SpecUnits, UnitsAreReadAndBadOnesRefusedNamingTheField) {
  json spec = load_spec_file(source_path("examples/triple_integrator.json"));
  spec["units"] = {{"x", {"m", "m/s", "m/s^2"}}, {"u", "m/s^3"}, {"t", "s"}};
  Units u = parse_units(spec, 3);
  EXPECT_EQ(u.state(1), "[m/s]");
  EXPECT_EQ(u.signal(0), "[m/s^3]");
  EXPECT_EQ(u.signal(2), "[(m/s^3)/s^2]");
  EXPECT_NO_THROW(parse_chain_problem(spec));
  Units v;
  v.u = "N";
  v.t = "ms";
  EXPECT_EQ(v.signal(1), "[N/ms]");
  EXPECT_EQ(v.signal(3), "[N/ms^3]");
  for (auto [bad, field] : {std::pair<json, std::string>{{{"x", {"m", "m/s"}}}, "units.x"},
                            {{{"u", "N\"; system(\"rm"}}, "units.u"},
                            {{{"t", ""}}, "units.t"},
                            {{{"u", 3}}, "units.u"},
                            {{{"v", "m"}}, "units.v"}}) {
    json s = spec;
    s["units"] = bad;
    try {
      parse_chain_problem(s);
      ADD_FAILURE() << bad.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }
}

}  // namespace
}  // namespace pbound
