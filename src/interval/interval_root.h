#pragma once
// The k-th root of a nonnegative interval, outward rounded: [lo^(1/k) rounded down,
// hi^(1/k) rounded up] (the root is increasing on [0, inf)). MPFR rounds each end in its
// direction, so the result contains a^(1/k) for every a in the interval.
#include "interval/interval.h"

namespace pbound {

// Precondition: a.lo() >= 0, k >= 1 (std::domain_error otherwise).
Interval root_interval(const Interval& a, unsigned long k);

}  // namespace pbound
