#pragma once
// A saturation of S(p) prepared for composition with truncated Taylor series of scalar T:
// its pieces on the whole real line (r < 0 by oddness: sigma(r) = -P(-r) there), with the
// coefficients converted to T. See model/jets.h for the breakpoint rule.
#include <memory>
#include <vector>

#include "certify/saturation.h"

namespace pbound {

template <class T>
class SaturationJet {
 public:
  explicit SaturationJet(const Saturation& sigma);
  ~SaturationJet();
  SaturationJet(const SaturationJet& other);
  SaturationJet& operator=(const SaturationJet& other);
  SaturationJet(SaturationJet&&) noexcept;
  SaturationJet& operator=(SaturationJet&&) noexcept;
  // d[j] = sigma^(j)(r) / j!, j = 0..count-1: the Taylor coefficients of sigma at r, which
  // compose it with any series whose constant term is r (numeric/jets.cpp). Interval scalars
  // join the pieces that r's range meets. With `coordinate`, r's range is exactly the range
  // [lo, hi] of a coordinate of a box (not an enclosure of one): then, when lo < hi, only the
  // pieces that meet (lo, hi) are used. That is exact on the closed box: at a breakpoint the
  // pieces agree in their derivatives of orders 0..p (sigma is C^p), jets of orders <= p read
  // no more, so the composition with the interior's pieces is the function itself on the
  // whole closed box, values and gradients (docs/tight-bounds.md).
  void taylor_coefficients(const T& r, T* d, int count, bool coordinate = false) const;
  // sigma(r) alone.
  T value(const T& r, bool coordinate = false) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbound
