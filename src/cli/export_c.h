#pragma once
// `pbound export --lang c`: the certified feedback u = nu(x) as a self-contained C99 header
// (double precision, no allocation, math.h only), with the certificate's summary in a comment.
#include <nlohmann/json.hpp>
#include <string>

#include "optimize/certified_loop.h"

namespace pbound {

// The header text. `spec` is the spec as read (its hash and name go in the comment block).
// Throws InputError for loops without a certificate (the paper's failing feedbacks).
std::string controller_header_c(const CertifiedLoop& c, const nlohmann::json& spec);

// FNV-1a (64 bit) of the spec's canonical JSON text (nlohmann's dump(): sorted keys, no
// spaces): identifies the spec a header was made from. Not a cryptographic hash.
std::string spec_hash(const nlohmann::json& spec);

}  // namespace pbound
