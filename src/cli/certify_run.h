#pragma once
// `certify` as a computation, shared by the CLI and the Python module: a spec's certified loop
// at a gain, optionally with tight bounds and a proof log, and the object `certify --json`
// prints.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "optimize/certified_loop.h"
#include "optimize/tight_certify.h"

namespace pbound {

struct CertifySettings {
  std::string lambda, beta;           // exact text; empty: the spec's gain, else the best certified
  std::string proof_log;              // also write FILE (JSON lines) and FILE.md; empty: none
  bool paper_min_R = false;           // chains: every order against min(R_1..R_p)
  std::optional<TightRequest> tight;  // also the branch-and-bound bounds at the gain
};

struct Certification {
  CertifiedLoop loop;     // with the tight orders (witnesses in the spec's coordinates) when asked
  nlohmann::json report;  // what `certify --json` prints
  std::string note;       // lti specs with tight bounds: whose bounds they are (lti_reduction_note)
};

// Throws InputError on bad input and for the two feedbacks without a certificate. With
// paper_min_R the spec is changed as the option records it (a design file written from it
// keeps the variant). The proof log is written before the function returns.
Certification certify_spec(nlohmann::json& spec, const CertifySettings& settings);

}  // namespace pbound
