#pragma once
// A spec's closed loop together with its certificate, at the gain the user asked for (or the
// spec's, or the best certified one): what measure, simulate, report and export all start from.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "certify/chain_certificate.h"
#include "certify/skew_certificate.h"
#include "numeric/closed_loop.h"
#include "optimize/search_domain.h"

namespace pbound {

struct CertifiedLoop {
  std::string system_type;
  ClosedLoop loop;
  std::string gain_name, gain_value;  // "lambda" / "beta" and its exact text; empty for failing feedbacks
  // bound[j], j = 0..p: a certified upper bound on sup_t |U^(j)(t)| over every trajectory
  // (R_0 for a chain's amplitude, by construction; P_j(1/lambda); c0 beta; M_j(beta)).
  // Empty for the two feedbacks the paper shows to fail: they have no certificate.
  std::vector<Rational> bound;
  std::vector<Rational> R;  // the spec's R_0..R_p (empty for failing feedbacks)
  std::optional<ChainCertificate> chain;
  std::optional<SkewCertificate> skew;
  std::optional<SearchDomain> compact;  // where the sup lives (certified loops only)
};

// Parses the spec and certifies it. lambda / beta: exact text overriding the spec's gain (empty:
// the spec's, else the smallest lambda / largest beta certified). Throws InputError on bad input.
CertifiedLoop certified_loop(const nlohmann::json& spec, const std::string& lambda, const std::string& beta);

}  // namespace pbound
