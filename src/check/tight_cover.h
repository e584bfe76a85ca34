#pragma once
// Shards (`certify --tight --shard K/N`): N proof logs, each checked on its own by check_log(),
// together cover the domain when their slabs tile it. combine_tight_shards confirms that and
// returns, per order, the combined bound (max of the shards' upper bounds) and the best
// witnessed lower bound (max of their lower bounds).
#include <vector>

#include "exact/rational.h"
#include "proof/format/fact.h"

namespace pbound::check {

struct CombinedBound {
  int order = 0;
  Rational upper, lower, R;
  std::string status;  // CERTIFIED (upper <= R_j), VIOLATED (lower > R_j), UNDECIDED
};

// Precondition: each log passed check_log(). Throws Mismatch unless the logs are of one family
// (integrator chains: tight.spec; skew-symmetric systems: tight.skew.spec; each either directly
// or after the same LTI reduction, lti.spec and lti.reduction equal), have the same spec
// and domain, name shards 1..N of the same N exactly once (a single log without a
// shard is its own whole domain), their slabs tile the domain (consecutive along the first
// coordinate, the whole domain in the others), and every order is bounded in every log.
std::vector<CombinedBound> combine_tight_shards(const std::vector<std::vector<Fact>>& checked_logs);

}  // namespace pbound::check
