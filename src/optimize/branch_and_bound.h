#pragma once
// Interval branch-and-bound for max |F| over a box (optimize/tight_objective.h).
//
// * Upper bound: the max over the current leaves of the cover of the upper end of |enclosure|.
//   Every leaf stays in the cover (pruned or not), so the bound is the max over a cover of the
//   domain: it holds whatever the lower bound was when a leaf was pruned.
// * Lower bound: |F| at points (box midpoints, and seeds from the sup search), enclosed
//   rigorously; the final witness is re-evaluated exactly (rational jets).
// * Branching: the open leaf with the largest upper bound first; it is bisected at the midpoint
//   of the coordinate with the largest smear (|dF/dv_i| over the box times its width, from the
//   objective's gradient), or of its widest coordinate (widths scaled by the domain's) when that
//   is over 4 times wider or there is no gradient. A leaf whose upper bound does not exceed the
//   lower bound is closed (pruned).
// * Decision mode (threshold R): leaves with upper <= R are closed too, and the search stops as
//   soon as the upper bound is <= R or a point with |F| > R is found (not at the gap).
// * Odd objectives (|F(-v)| = |F(v)|, TightObjective::odd_coordinate) on a box symmetric
//   about 0 search the half v_k >= 0 only (the tree's root gets a mirror leaf).
// * Threads evaluate the children of a fixed-size batch of leaves; the batch, the order in which
//   results are merged, and so the whole cover and verdict, do not depend on the thread count
//   (only a time limit makes a run depend on the machine).
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exact/rational.h"
#include "optimize/tight_objective.h"

namespace pbound {

// A snapshot of a running search, for progress lines (upper: the bound over the leaves so far;
// lower: the best proven |F| at a point so far).
struct BnbProgress {
  long boxes = 0;
  double upper = 0, lower = 0, seconds = 0;
};

struct BnbOptions {
  double gap = 0.01;             // stop when upper - lower <= gap * upper
  long max_boxes = 4000000;      // boxes evaluated (children of bisections)
  double time_limit = 0;         // seconds, 0: none
  int threads = 0;               // 0: all cores
  std::optional<Rational> threshold;  // decision mode: decide max |F| <= threshold
  std::vector<std::vector<double>> seeds;  // points whose |F| seeds the lower bound
  bool keep_cover = false;       // record leaves and the bisection tree (proof logs)
  std::vector<double> root_lo, root_hi;  // domain override (a shard); empty: the objective's
  // Stop (time_hit) at this instant too: the run's overall budget, so that what was found so
  // far is reported before the process's own limit ends it.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  // Called every progress_seconds with a snapshot (from the calling thread, between batches).
  std::function<void(const BnbProgress&)> progress;
  double progress_seconds = 5;
};

// A node of the bisection tree: a leaf (dim < 0) or split at `at` along `dim` into children
// `left` (below) and left + 1 (above). A mirror leaf (only the lower child of the root, split at
// 0 along the objective's odd coordinate of a box symmetric about 0) is the mirror image of its
// sibling: it has no enclosure of its own, |F| there is |F| at the mirrored points.
struct BnbNode {
  int dim = -1;
  double at = 0;
  long left = -1;
  bool mirror = false;
};

struct BnbLeaf {
  long node = 0;
  std::vector<double> lo, hi;
  Interval enclosure;  // contains F over the box
};

struct BnbResult {
  Rational upper;                // proven: max |F| over the domain <= upper
  Rational lower;                // proven: lower <= |F(witness)|; equal to it when F(witness) is rational
  std::vector<double> witness;   // search variables (exact doubles)
  ExactValue witness_value;      // F(witness), exact (signed): a rational, or an algebraic number (skew, q > 1)
  long boxes = 0;                // enclosures computed
  double seconds = 0;
  bool gap_reached = false, budget_hit = false, time_hit = false;
  bool decided_above = false, decided_below = false;  // decision mode outcomes
  std::vector<BnbNode> tree;     // keep_cover: node 0 is the root
  std::vector<BnbLeaf> leaves;   // keep_cover: every leaf, in node order
  std::vector<double> root_lo, root_hi;      // the box covered (a shard's slab, or the domain)
  std::vector<double> domain_lo, domain_hi;  // the objective's whole domain
};

BnbResult maximize_abs(const TightObjective& obj, const BnbOptions& options);

// upper - lower relative to upper (0 when upper is 0).
double relative_gap(const Rational& upper, const Rational& lower);

}  // namespace pbound
