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
#include "proof/emit/proof_log_writer.h"

namespace pbound {

// Precondition: every order was run with keep_cover.
std::vector<Fact> tight_chain_facts(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                                    const std::vector<TightOrder>& orders);
// The same as a proof log (its jsonl() and markdown() are what --proof-log writes).
ProofLog tight_chain_log(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req,
                            const std::vector<TightOrder>& orders);

// Skew-symmetric systems (optimize/tight_skew.h), rules "tight.skew.*", checked by
// check/tight_skew_rules.cpp, which derives P_j again from the spec:
//   tight.skew.spec     A, b, R_0..R_p, alpha, beta, the hemisphere's q, m (2 alpha - 1 = m/q),
//                       and the diagonal metric D when it is not I (docs/lti.md, Case 2);
//   tight.skew.domain   the box prod [-c_i, c_i] x [0, 1] of (w, tau), c_i^2 D_i >= 1, holding
//                       the closed hemisphere |w|_D^2 + tau^(2q) = 1 (docs/tight-bounds.md), or a
//                       shard of it;
//   tight.skew.leaf     as tight.leaf, for P_j(w, tau); "empty" when the box misses the hemisphere;
//   tight.skew.witness  an exact rational point (w, tau) of the hemisphere, P_j there, and the
//                       state x = w / tau^q (null at tau = 0, a limit at infinity); for q > 1
//                       and an irrational tau, no point: the state x, an interval holding tau
//                       and the rational lower bound <= |U^(j)(x)| (the bound's lower);
//   tight.skew.bound    as tight.bound.
// Precondition: every order of tight_skew_orders(cert, beta, req) run with keep_cover.
std::vector<Fact> tight_skew_facts(const SkewCertificate& cert, const Rational& beta, const TightRequest& req,
                                   const std::vector<TightOrder>& orders);
ProofLog tight_skew_log(const SkewCertificate& cert, const Rational& beta, const TightRequest& req,
                           const std::vector<TightOrder>& orders);

}  // namespace pbound
