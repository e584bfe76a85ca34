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
  // out = sigma(f) truncated to len terms; tmp1, tmp2 are len-entry scratch buffers.
  void compose(const T* f, T* out, T* tmp1, T* tmp2, int len) const;
  // sigma(r) alone.
  T value(const T& r) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbound
