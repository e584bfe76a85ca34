#pragma once
// What the branch-and-bound (optimize/branch_and_bound.h) maximizes: |F(v)| over a box of
// search variables v, where F(v) = U^(j) at the state that v stands for. An objective
// provides, per thread, a rigorous enclosure of F over a box, a rigorous enclosure of F at a
// point, and the exact value of F at a point with exact (double = dyadic) coordinates: a
// rational, or (skew systems with 2 alpha - 1 not an integer) an algebraic number Q(tau) whose
// sign and comparisons are decided exactly (exact/exact_value.h).
#include <memory>
#include <string>
#include <vector>

#include "exact/exact_value.h"
#include "exact/rational.h"
#include "interval/interval.h"

namespace pbound {

// One thread's evaluators (jets hold workspace, so each thread has its own).
class TightEvaluator {
 public:
  virtual ~TightEvaluator() = default;
  // Contains F(v) for every v in the box [lo, hi] (rigorous, outward rounded); at_mid, when
  // not null, receives the enclosure of F at the box's midpoint lo + (hi - lo)/2 (computed anyway).
  virtual Interval enclose(const std::vector<double>& lo, const std::vector<double>& hi, Interval* at_mid = nullptr) = 0;
  // Contains F(v) at the point v (rigorous).
  virtual Interval at_point(const std::vector<double>& v) = 0;
  // The smear of the box last passed to enclose(): per coordinate, the magnitude of dF/dv_i
  // over the box times the box's width in v_i, i.e. that coordinate's share of the mean-value
  // form's width (the branch-and-bound bisects the largest). False: no gradient at hand.
  virtual bool last_smear(std::vector<double>& smear) const {
    (void)smear;
    return false;
  }
  // Enclosures whose magnitude is already at most `level` need not be refined by costlier
  // forms (the branch-and-bound closes such boxes anyway: they are below its lower bound or
  // its decision threshold). Only the work depends on it, never the soundness.
  virtual void enough_below(double level) { (void)level; }
};

class TightObjective {
 public:
  virtual ~TightObjective() = default;
  virtual int dim() const = 0;
  // The domain: a box whose ends are doubles (exact), covering the set that carries the sup.
  virtual std::vector<double> lower() const = 0;
  virtual std::vector<double> upper() const = 0;
  virtual std::unique_ptr<TightEvaluator> evaluator() const = 0;
  // F at the exact point that v stands for (v's doubles are exact rationals), exactly.
  virtual ExactValue exact(const std::vector<double>& v) const = 0;
  // The state (original coordinates) that v stands for, exactly.
  virtual std::vector<Rational> state(const std::vector<double>& v) const = 0;
  // Per coordinate, points where F changes its formula (chains: the saturations'
  // breakpoints, as doubles): a box with one of them strictly inside is split there first, so
  // that every box lies in one piece per coordinate. Empty: none.
  virtual std::vector<std::vector<double>> breakpoints() const { return {}; }
  // A coordinate k such that |F(-v)| = |F(v)| for every v of the domain, so that a box
  // symmetric about 0 needs only its half v_k >= 0 searched; -1: no such symmetry.
  virtual int odd_coordinate() const { return -1; }
};

}  // namespace pbound
