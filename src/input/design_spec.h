#pragma once
// The "design" block of a design file: a spec that `pbound tune -o` or `pbound certify -o`
// wrote, whose gain (lambda or beta, and mu_max) is the tuned one, together with what its
// certificate was when it was written:
//   "design": {"written_by": "pbound tune --tight", "certificate": "tight",
//              "lambda": "p/q", "lambda_float": 1.756,
//              "orders": [{"order": 0, "R": "2", "upper": "2", "source": "construction", "status": "CERTIFIED"}, ...],
//              "tight": {"gap": 0.01, "max_boxes": 4000000},
//              "proof_log": {"path": "design.jsonl", "sha256": "<64 hex digits>"},
//              "refuted": {"lambda": "p/q", "order": 2, "lower": "p/q"}}
// Exact values follow the output naming rule (a "p/q" string, the float beside it under
// key + "_float", informational). The record is what was proven then; commands that use it
// (simulate, report, export) prove it again from the spec (cli/design_file.h), never trust it.
#include <optional>
#include <string>
#include <vector>

#include "input/spec.h"

namespace pbound {

struct DesignOrder {
  int order = 0;
  Rational upper;
  std::optional<Rational> lower;
  std::string source, status;
};

struct DesignRecord {
  std::string written_by;
  std::string certificate;  // "recursion", "hemisphere" or "tight"
  std::string gain_name;    // "lambda" or "beta"
  Rational gain;
  std::vector<DesignOrder> orders;
  double gap = 0.01;        // tight: the options the bounds were computed with
  long max_boxes = 4000000;
  std::string proof_log_path, proof_log_sha256;  // empty: no proof log was written
};

// spec["design"], validated; nullopt without one. The gain must be the spec's own ("lambda" or
// "beta" at the top level): a design whose gain was edited no longer describes its spec.
// Throws InputError naming the field.
std::optional<DesignRecord> parse_design(const json& spec);

}  // namespace pbound
