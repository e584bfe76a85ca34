#pragma once
// Spec files (JSON) -> validated problems. Every number is exact: a JSON number, read from its
// decimal text (0.1 is 1/10, 1e-3 is 1/1000; input/spec_json.h), or a string holding an
// integer, a fraction ("1/12") or a decimal ("6.5" is 13/2). Any problem with the input throws
// InputError naming the field; an unknown key or type also names the nearest known one.
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "certify/chain_certificate.h"
#include "certify/lti_certificate.h"
#include "certify/saturation.h"
#include "certify/skew_problem.h"
#include "exact/input_error.h"

namespace pbound {

using nlohmann::json;

// Reads and parses a JSON file (parse_spec_json); a missing file, a file above kMaxSpecBytes
// (checked before parsing), malformed JSON or a key repeated in an object is an InputError.
constexpr std::size_t kMaxSpecBytes = 4u << 20;
json load_spec_file(const std::string& path);

// The value of system.type: one of integrator_chain, skew_symmetric, lti,
// ssy_double_integrator, oscillator_saturated (anything else is an InputError).
std::string system_type(const json& spec);

ChainProblem parse_chain_problem(const json& spec);

// Spec: {"system": {"type": "skew_symmetric", "A": [[..]], "b": [..]}, "p": 1, "R": [..],
//        "alpha": "1/2", "beta": "0.35"}. Checks exactly: A square and skew-symmetric, (A, b)
// controllable, alpha >= 1/2, R has p + 1 positive entries, beta > 0. Throws InputError.
SkewProblem parse_skew_problem(const json& spec);
// p, R, alpha and beta of a skew-type spec (shared with the LTI parser).
void parse_skew_gains(const json& spec, SkewProblem& pr);
// A square matrix of exact numbers, dimension 1..max_n.
RationalMatrix parse_square_matrix(const json& v, const std::string& field, int max_n);

// Spec: {"system": {"type": "lti", "A": [[..]], "b": [..]}, "p": .., "R": [..], then the keys of
// the case the reduction lands in: Case 1 (critical eigenvalues zero) those of an
// integrator_chain ("saturation", "mu_max", "lambda", "against_min_R"), Case 2 (simple
// imaginary critical eigenvalues) those of a skew_symmetric system ("alpha", "beta").
// Systems outside the paper are InputError("system", reason) (certify/lti_transform.h).
LtiProblem parse_lti_problem(const json& spec);
// Applies a --lambda (Case 1) or --beta (Case 2) option given as exact text (empty: none).
void set_lti_gain(LtiProblem& pr, const std::string& lambda, const std::string& beta);

// Field readers shared by every spec parser. `field` is the path shown in messages.
const json& require(const json& obj, const std::string& key, const std::string& field);
// Exact numbers in a spec have numerator and denominator below 2^kMaxInputBits.
constexpr std::size_t kMaxInputBits = 1000;
Rational parse_exact(const json& v, const std::string& field);
std::vector<Rational> parse_exact_list(const json& v, const std::string& field);
int parse_int(const json& v, const std::string& field, int lo, int hi);
// The bounds R_0..R_p of spec["R"]: p + 1 positive exact numbers.
std::vector<Rational> parse_bounds(const json& spec, int p);
void reject_unknown_keys(const json& obj, const std::set<std::string>& allowed, const std::string& field);
// One saturation object (paper_quartic, piecewise, hermite); membership is checked later.
Saturation parse_saturation(const json& v, const std::string& field);

}  // namespace pbound
