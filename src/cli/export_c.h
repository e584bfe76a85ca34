#pragma once
// `pbound export --lang c`: the certified feedback u = nu(x) as a self-contained C99 header
// (no allocation, math.h only), with the certificate's summary in a comment and as macros.
//
// The code is generated from the engine's own jets recorded on a tape (numeric/tape.h): the
// feedback is the tape of order 0, and with `derivatives` U, U', ..., U^(p) are the tape of
// order p, so the header computes what the engine computes, operation for operation, with the
// exact coefficients printed as C literals (the nearest double, or float).
//
// Names: NAME_feedback, NAME_derivatives, macros NAME_N, NAME_P, NAME_LAMBDA (or NAME_BETA),
// NAME_R<j>, NAME_BOUND<j> (the certified bound, rounded up), NAME_CERTIFICATE, NAME_CERTIFIED,
// the guard NAME_H, and NAME_sat<k>_* for the saturation tables (NAME upper-cased for macros),
// so headers exported with different names can be included in one program.
#include <nlohmann/json.hpp>
#include <string>

#include "optimize/certified_loop.h"
#include "input/units.h"

namespace pbound {

struct CExportOptions {
  std::string name;            // a C identifier (c_identifier)
  bool derivatives = false;    // also NAME_derivatives(x, d): d[j] = U^(j)(x), j = 0..p
  std::string type = "double"; // "double" or "float"
  Units units;
};

// The header text. `spec` is the spec as read (its hash and name go in the comment block).
// Throws InputError for loops without a certificate (the paper's failing feedbacks).
std::string controller_header_c(const CertifiedLoop& c, const nlohmann::json& spec, const CExportOptions& options);

// A C identifier from a file name: its stem with every other character replaced by '_', a
// leading digit prefixed with "c_" ("2nd-order.json" -> "c_2nd_order"); empty -> "controller".
std::string c_identifier_from_path(const std::string& path);
// Throws InputError("--name", ...) unless name is a C identifier of at most 63 characters that
// does not start with '_' (reserved to the implementation).
void check_c_identifier(const std::string& name);

// FNV-1a (64 bit) of the spec's canonical JSON text (nlohmann's dump(): sorted keys, no
// spaces): identifies the spec a header was made from. Not a cryptographic hash.
std::string spec_hash(const nlohmann::json& spec);

}  // namespace pbound
