#pragma once
// Turns tight chain certificates (optimize/tight_certify.h) into proof facts, rules "tight.*",
// checked by check/tight_rules.cpp without the producer's code:
//   tight.spec     the closed loop: gains k_i, a_i, the saturations' pieces (r >= 0), R_j, p;
//   tight.domain   the ChainBox and the reduction that makes it carry the sup
//                  (docs/where-the-sup-lives.md, "Integrator chains"), or a shard of it;
//   tight.leaf     one leaf of the cover: its box (exact dyadic ends) and an enclosure of F_j
//                  over it (exact rationals, already rounded outward by the producer);
//   tight.witness  a point w of the domain, the state x(w), F_j(x) exactly;
//   tight.bound    the cover as a bisection tree (preorder; its leaves are the cited
//                  tight.leaf facts in that order), the bound = max of the leaves' |enclosure|,
//                  the witness's |F_j|, and the verdict against R_j.
#include <string>
#include <vector>

#include "optimize/tight_certify.h"
#include "proof/format/fact.h"

namespace pbound {

// Precondition: every order was run with keep_cover.
std::vector<Fact> tight_chain_facts(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                                    const std::vector<TightOrder>& orders);
// The same as JSON lines.
std::string tight_chain_log(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                            const std::vector<TightOrder>& orders);

}  // namespace pbound
