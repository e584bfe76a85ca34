#include "cli/design_file.h"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>

#include "cli/output_files.h"
#include "json/exact_field.h"
#include "json/exact_json.h"
#include "input/design_spec.h"
#include "input/sha256.h"
#include "input/spec_json.h"
#include "exact/rational_convert.h"

namespace pbound {

namespace {
namespace fs = std::filesystem;

std::string exact_name(const CertifiedLoop& c) { return c.chain ? "recursion" : "hemisphere"; }

std::string read_bytes(const fs::path& p, bool& ok) {
  std::ifstream in(p, std::ios::binary);
  ok = static_cast<bool>(in);
  if (!ok) return {};
  try {  // libstdc++ throws from the buffer on a read error
    std::string bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>{});
    ok = !in.bad();
    return bytes;
  } catch (const std::exception&) {
    ok = false;
    return {};
  }
}

// The record against what was proven now, order by order: identical, or what differs.
std::string compare_with_record(const CertifiedLoop& c, const DesignRecord& d) {
  std::string diff;
  for (const DesignOrder& o : d.orders) {
    if (o.order >= static_cast<int>(c.orders.size())) continue;
    const OrderBound& now = c.orders[o.order];
    const std::string status = status_name(now.status);
    if (o.upper != now.upper || o.status != status)
      diff += fmt::format("{}order {}: recorded {} (upper {}), now {} (upper {})", diff.empty() ? "" : "; ", o.order, o.status,
                          readable_decimal(o.upper, 10, Rounding::Up), status, readable_decimal(now.upper, 10, Rounding::Up));
  }
  return diff.empty() ? "the same bounds as the design records" : "differs from the design's record: " + diff;
}

std::string proof_log_note(const DesignRecord& d, const std::string& spec_path) {
  if (d.proof_log_path.empty()) return "";
  fs::path p = d.proof_log_path;
  if (p.is_relative()) p = fs::path(spec_path).parent_path() / p;
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (ec || !fs::exists(st)) return "; its proof log " + p.string() + " is not there";
  if (!fs::is_regular_file(st)) return "; its proof log " + p.string() + " is not a regular file (not read)";  // a pipe or device never ends
  bool ok = false;
  std::string bytes = read_bytes(p, ok);
  if (!ok) return "; its proof log " + p.string() + " cannot be read";
  if (sha256_hex(bytes) != d.proof_log_sha256) return "; its proof log " + p.string() + " has changed since (SHA-256 differs)";
  return "; its proof log " + p.string() + " matches the recorded SHA-256 (pbound check re-derives it independently)";
}

std::string tight_text(const TightRequest& r) { return fmt::format("branch-and-bound, gap {:g}", r.bnb.gap); }
}  // namespace

CertifiedLoop certified_for_use(const nlohmann::json& spec, const std::string& spec_path, const CertificateRequest& req) {
  const bool given_gain = !req.lambda.empty() || !req.beta.empty();
  if (req.tight.tight) (void)tight_request(req.tight);  // bad options fail before any work
  CertifiedLoop c = certified_loop(spec, req.lambda, req.beta);
  std::optional<DesignRecord> d = parse_design(spec);
  const bool design_applies = d && !(given_gain && c.gain != d->gain);
  if (!c.certified()) return c;
  if (req.tight.tight) {
    TightRequest tr = tight_request(req.tight);
    add_tight(c, tr);
    c.certificate_note = "computed now (--tight: " + tight_text(tr) + ")";
    if (design_applies && d->certificate == "tight") c.certificate_note += "; " + compare_with_record(c, *d);
  } else if (design_applies && d->certificate == "tight") {
    TightRequest tr;
    tr.bnb.gap = d->gap;
    tr.bnb.max_boxes = d->max_boxes;
    add_tight(c, tr);
    c.certificate_note = "the design's, proven again now (" + tight_text(tr) + "): " + compare_with_record(c, *d) +
                         proof_log_note(*d, spec_path);
  } else {
    if (d && !design_applies)
      c.certificate_note = "the design's " + d->certificate + " certificate is for " + d->gain_name + " = " +
                           exact_string(d->gain) + ", not the given one; ";
    if (req.tight_when_needed && !c.all_hold()) {
      TightRequest tr = tight_request(req.tight);
      add_tight(c, tr);
      c.certificate_note += "the " + exact_name(c) + " certificate does not prove every order at this gain, so the tight one "
                            "was computed (" + tight_text(tr) + ")";
    } else {
      c.certificate_note += "computed from the spec (exact)";
      if (design_applies) c.certificate_note += "; " + compare_with_record(c, *d);
    }
  }
  return c;
}

nlohmann::json design_json(const nlohmann::json& spec, const CertifiedLoop& c, const DesignExtras& x, const std::string& design_path) {
  nlohmann::json out = with_literals_as_strings(spec);  // a number as the user wrote it: "0.1"
  out.erase("design");
  out[c.gain_name] = exact_string(c.gain);
  if (!x.mu_max.empty()) out["mu_max"] = exact_json(x.mu_max);
  nlohmann::json d;
  d["written_by"] = x.written_by;
  d["certificate"] = c.certificate;
  put_exact(d, c.gain_name, c.gain);
  d["orders"] = nlohmann::json::array();
  for (std::size_t j = 0; j < c.orders.size(); ++j) {
    const OrderBound& o = c.orders[j];
    nlohmann::json e = {{"order", j}};
    put_exact(e, "R", c.R[j]);
    put_exact(e, "upper", o.upper, Rounding::Up);
    if (o.lower) put_exact(e, "lower", round_dyadic(*o.lower, 64, Rounding::Down), Rounding::Down);  // still a lower bound, and short
    e["source"] = o.source;
    e["status"] = status_name(o.status);
    d["orders"].push_back(e);
  }
  if (c.certificate == "tight") d["tight"] = {{"gap", x.tight.bnb.gap}, {"max_boxes", x.tight.bnb.max_boxes}};
  if (!x.proof_log.empty()) {
    bool ok = false;
    std::string bytes = read_bytes(x.proof_log, ok);
    if (!ok) throw OutputError("cannot read back the proof log '" + x.proof_log + "' to hash it");
    fs::path dir = fs::absolute(fs::path(design_path)).parent_path();
    fs::path rel = fs::absolute(fs::path(x.proof_log)).lexically_relative(dir);
    d["proof_log"] = {{"path", rel.empty() ? x.proof_log : rel.string()}, {"sha256", sha256_hex(bytes)}};
  }
  if (x.refuted && x.refuting) {
    nlohmann::json r = {{"order", x.refuting->order}};
    put_exact(r, c.gain_name, *x.refuted);
    put_exact(r, "lower", round_dyadic(x.refuting->bnb.lower, 64, Rounding::Down), Rounding::Down);
    d["refuted"] = r;
  }
  if (std::isfinite(x.decay_rate)) d["decay_rate"] = x.decay_rate;
  out["design"] = d;
  return out;
}

// A spec's keys in the order a reader expects (the rest alphabetically, the design block last).
nlohmann::ordered_json readable(const nlohmann::json& spec) {
  static const char* first[] = {"name", "comment", "system", "p", "R", "saturation", "mu_max", "lambda", "against_min_R",
                                "alpha", "beta", "metric_scale", "invariant_form", "units", "simulation"};
  nlohmann::ordered_json out;
  for (const char* k : first)
    if (spec.contains(k)) out[k] = spec[k];
  for (auto it = spec.begin(); it != spec.end(); ++it)
    if (!out.contains(it.key()) && it.key() != "design") out[it.key()] = *it;
  if (spec.contains("design")) out["design"] = spec["design"];
  return out;
}

void write_design_file(const std::string& path, const nlohmann::json& design, const std::vector<std::string>& inputs) {
  write_files_atomically({{path, readable(design).dump(2) + "\n", "-o"}}, inputs);
}

std::string certificate_line(const CertifiedLoop& c) {
  if (!c.certified()) return "certificate: none (the paper shows this feedback is not p-bounded for p >= 1)";
  std::string what = c.certificate == "tight"      ? "tight (branch-and-bound, with the " + exact_name(c) + " certificate's bound where better)"
                     : c.certificate == "recursion" ? "recursion (Theorem 1, Assertion 2 expanded exactly)"
                                                    : "hemisphere (Theorem 2, exact bounds on the hemisphere)";
  return "certificate: " + what + (c.certificate_note.empty() ? "" : "; " + c.certificate_note);
}

}  // namespace pbound
