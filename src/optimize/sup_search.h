#pragma once
// Numerical search for sup |U^(j)| over a compact search domain (model/search_domain.h):
// NLopt DIRECT-L (global, deterministic) over the box of search variables, then a multistart
// Ipopt polish (limited-memory quasi-Newton) with the exact gradient of |U^(j)| obtained by
// running the jets on Tangent scalars. Every value found is attained at a state, so it is a
// LOWER bound on the true sup, never a certificate.
#include <string>
#include <vector>

#include "numeric/closed_loop.h"
#include "optimize/search_domain.h"

namespace pbound {

struct SearchOptions {
  unsigned long seed = 1;     // random starts of the polish (DIRECT-L is deterministic)
  long max_evals = 30000;     // jet evaluations per order (a gradient counts n); checked once
                              // per Ipopt iteration, so an order may end a few evaluations over
  double time_limit = 0;      // seconds for the whole search (all orders); 0: none
  int starts = 6;             // polish starts: the DIRECT-L best, its runners-up, random points
  double global_share = 0.7;  // part of the budget given to DIRECT-L
};

struct OrderResult {
  int order = 0;
  double sup_found = 0;         // max |U^(j)| seen: a lower bound on sup_t |U^(j)(t)|
  double value_at_witness = 0;  // the signed U^(j) at the witness
  std::vector<double> witness;  // state, original coordinates
  double witness_norm = 0;
  long evals = 0;
  long global_evals = 0, polish_evals = 0;
  double seconds = 0;
  bool budget_hit = false;      // max-evals exhausted before the polish finished
  bool time_hit = false;        // the time limit stopped the search (results not reproducible)
  long nonfinite = 0;           // evaluations that returned NaN/inf (treated as 0; should be 0)
  bool at_infinity_cap = false; // Compactified domain: the witness is at the |x| cap
};

struct SearchReport {
  std::vector<OrderResult> orders;  // j = 1..p
  std::string domain;               // human description of the search domain
};

SearchReport search_sup(const ClosedLoop& loop, const SearchDomain& domain, const SearchOptions& options);

std::string describe(const SearchDomain& d);

}  // namespace pbound
