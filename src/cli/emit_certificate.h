#pragma once
// The common tail of `pbound certify`: write the proof log (JSON lines and Markdown) when asked,
// then print the certificate as JSON or as text.
#include <iostream>
#include <string>

#include "cli/output_files.h"
#include "proof/format/proof_log.h"

namespace pbound {

template <class Certificate, class BuildLog, class ToJson, class PrintText>
int emit_certificate(const Certificate& cert, const std::string& proof_log, bool as_json, BuildLog build_log, ToJson to_json,
                     PrintText print_text) {
  if (!proof_log.empty()) {
    ProofLog log = build_log(cert);
    write_files_atomically({{proof_log, log.jsonl(), "--proof-log"}, {markdown_path_for(proof_log), log.markdown(), "--proof-log"}});
  }
  if (as_json)
    std::cout << to_json(cert).dump(2) << "\n";
  else
    print_text(std::cout, cert);
  return 0;
}

}  // namespace pbound
