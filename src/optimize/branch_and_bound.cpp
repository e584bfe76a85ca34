#include "optimize/branch_and_bound.h"

#include "exact/budget_error.h"
#include "optimize/box_farm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <queue>
#include <system_error>
#include <thread>
#include <tuple>

namespace pbound {

double relative_gap(const Rational& upper, const Rational& lower) {
  if (upper <= 0) return 0;
  return Rational((upper - lower) / upper).get_d();
}

namespace {
constexpr int kBatch = 64;  // leaves bisected per round (fixed: the cover must not depend on threads)

double abs_upper(const Interval& e) { return std::max(std::fabs(e.lo()), std::fabs(e.hi())); }
double abs_lower(const Interval& e) { return e.contains_zero() ? 0.0 : std::min(std::fabs(e.lo()), std::fabs(e.hi())); }

// Every enclosure is widened by 2^-30 of its magnitude (outward): a checker that re-derives it
// with other arithmetic (check/tight_rules.cpp) then has room for its own rounding.
// An exact [0, 0] (a skew box that holds no point of the hemisphere, proven with outward
// rounding, so the checker's exact test proves it too) needs no room and gets none: its slack
// would be written as a 300-digit rational in the proof log.
Interval with_slack(const Interval& e) {
  if (e.lo() == 0 && e.hi() == 0) return e;
  double eps = std::ldexp(std::max(std::fabs(e.lo()), std::fabs(e.hi())), -30) + 1e-300;
  return e + Interval(-eps, eps);
}

struct Open {
  double up;
  long node;
  std::vector<double> lo, hi;
  Interval enc;
  std::vector<double> smear;  // empty: bisect the widest scaled coordinate
};
struct Later {  // max-heap on the upper bound, ties by node id (deterministic)
  bool operator()(const Open& a, const Open& b) const { return a.up != b.up ? a.up < b.up : a.node > b.node; }
};

using Child = BoxEvaluation;

std::vector<double> midpoint(const std::vector<double>& lo, const std::vector<double>& hi) {
  std::vector<double> m(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) m[i] = lo[i] + 0.5 * (hi[i] - lo[i]);
  return m;
}

// The largest double that is <= q (q finite), so that d <= down(q) implies d <= q.
double down(const Rational& q) {
  double d = q.get_d();
  if (Rational(d) > q) d = std::nextafter(d, -INFINITY);
  return d;
}

// The widest coordinate relative to the domain (ties: the lowest index).
int widest(const Open& b, const std::vector<double>& scale) {
  int d = 0;
  for (int i = 1; i < static_cast<int>(b.lo.size()); ++i)
    if ((b.hi[i] - b.lo[i]) / scale[i] > (b.hi[d] - b.lo[d]) / scale[d]) d = i;
  return d;
}

// The coordinate to bisect: the largest smear (the largest share of the mean-value form's
// width, Ibex's "smear" heuristic), unless the widest coordinate is more than kWidthRatio times
// wider (relative to the domain): the smear ignores the natural extension's width, and a
// coordinate never cut would keep the boxes long. Without a smear, or when it is all zero, the
// widest. Ties go to the lowest index, so the choice is deterministic. kWidthRatio = 4 was
// chosen on the paper's triple integrator and hermite chains n = 3, 4 (README, "Tight bounds"):
// pure smear needs 1.5x the boxes on the paper's U'', pure width 4x on its U'.
constexpr double kWidthRatio = 4;
int bisection_coordinate(const Open& b, const std::vector<double>& scale) {
  const int n = static_cast<int>(b.lo.size());
  int d = 0;
  if (static_cast<int>(b.smear.size()) == n) {
    for (int i = 1; i < n; ++i)
      if (b.smear[i] > b.smear[d]) d = i;
    int w = widest(b, scale);
    if ((b.hi[w] - b.lo[w]) / scale[w] > kWidthRatio * (b.hi[d] - b.lo[d]) / scale[d]) return w;
    if (b.smear[d] > 0 && b.lo[d] < b.hi[d]) return d;
  }
  return widest(b, scale);
}

// A breakpoint strictly inside the box, as (coordinate, point): the coordinate with the largest
// smear among those that have one (the widest scaled one without a smear), at its breakpoint
// nearest to the middle. Splitting there first puts every box in one piece per coordinate; the
// point is then an end of both halves, so no box is split twice at it.
std::optional<std::pair<int, double>> breakpoint_split(const Open& b, const std::vector<std::vector<double>>& breaks,
                                                       const std::vector<double>& scale) {
  std::optional<std::pair<int, double>> best;
  double best_weight = -1;
  for (int i = 0; i < static_cast<int>(breaks.size()) && i < static_cast<int>(b.lo.size()); ++i) {
    const double mid = b.lo[i] + 0.5 * (b.hi[i] - b.lo[i]);
    std::optional<double> at;
    for (double x : breaks[i])
      if (b.lo[i] < x && x < b.hi[i] && (!at || std::fabs(x - mid) < std::fabs(*at - mid))) at = x;
    if (!at) continue;
    const double weight = b.smear.size() == b.lo.size() ? b.smear[i] : (b.hi[i] - b.lo[i]) / scale[i];
    if (weight > best_weight) {
      best_weight = weight;
      best = std::make_pair(i, *at);
    }
  }
  return best;
}

bool mirror_symmetric(const std::vector<double>& lo, const std::vector<double>& hi) {
  for (std::size_t i = 0; i < lo.size(); ++i)
    if (lo[i] != -hi[i]) return false;
  return true;
}

// Evaluates every child: across the processes of the farm when there is one, else with one
// evaluator per thread (child i goes to thread i % threads).
void evaluate(std::vector<Child>& kids, std::vector<std::unique_ptr<TightEvaluator>>& ev, double level) {
  for (auto& e : ev) e->enough_below(level);
  if (BoxFarm* farm = box_farm(); farm && farm->active()) {
    farm->evaluate(kids, level, *ev[0]);
    return;
  }
  int T = static_cast<int>(ev.size());
  std::vector<std::exception_ptr> errors(T);
  auto work = [&](int t) {
    try {
      for (std::size_t i = t; i < kids.size(); i += T) {
        evaluate_box(kids[i], *ev[t]);
      }
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  if (T == 1 || kids.size() < 2) {
    work(0);
  } else {
    // A thread the system cannot start (no address space left for its stack under --max-memory)
    // leaves its share to this one: the same boxes, evaluated in order.
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(T));  // no allocation between starting threads and joining them
    std::vector<int> not_started;
    not_started.reserve(static_cast<std::size_t>(T));
    for (int t = 1; t < T; ++t) {
      try {
        pool.emplace_back(work, t);
      } catch (const std::system_error&) {
        not_started.push_back(t);
      }
    }
    work(0);
    for (int t : not_started) work(t);
    for (auto& th : pool) th.join();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}
}  // namespace

namespace {
// Aborts the other processes' part of a search that this process leaves by an exception.
struct FarmSearch {
  BoxFarm* farm;
  bool done = false;
  ~FarmSearch() {
    if (farm && !done) farm->abandon();
  }
};

// The search itself, up to the witness's exact value.
BnbResult search(const TightObjective& obj, const BnbOptions& o) {
  auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const int n = obj.dim();
  BnbResult res;
  res.root_lo = o.root_lo.empty() ? obj.lower() : o.root_lo;
  res.root_hi = o.root_hi.empty() ? obj.upper() : o.root_hi;
  res.domain_lo = obj.lower();
  res.domain_hi = obj.upper();
  // Widths are compared relative to the whole domain's (not a shard's), so that a shard is cut
  // into boxes of the same shapes as a single run would use.
  std::vector<double> scale(n);
  for (int i = 0; i < n; ++i) scale[i] = res.domain_hi[i] > res.domain_lo[i] ? res.domain_hi[i] - res.domain_lo[i] : 1.0;


  BoxFarm* farm = box_farm();
  if (farm && !farm->active()) farm = nullptr;
  FarmSearch in_farm{farm};
  if (farm) farm->begin(res.root_lo, res.root_hi);
  // With a farm, each process evaluates with one thread (a rank per core).
  int T = farm ? 1 : o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  const int batch = farm ? farm->batch_leaves() : kBatch;
  std::vector<std::unique_ptr<TightEvaluator>> ev;
  for (int t = 0; t < T; ++t) ev.push_back(obj.evaluator());

  const bool decide = o.threshold.has_value();
  const double R = decide ? down(*o.threshold) : 0;

  double best = -1;  // proven lower bound of |F| at `best_at`
  std::vector<double> best_at;
  auto offer = [&](const Interval& at, const std::vector<double>& v) {
    double l = abs_lower(at);
    if (l > best) {
      best = l;
      best_at = v;
    }
  };
  // Seeds are clamped into the objective's domain. A seed in the covered box (a shard's slab,
  // or the whole domain) is a witness candidate. One outside it still bounds the sup over all
  // shards from below, so it may prune this shard's boxes (the max over the shards is
  // unchanged), but it cannot be this shard's witness: the shard's lower bound must be attained
  // in the box its leaves cover, or it would exceed their upper bound.
  const std::vector<double> dlo = obj.lower(), dhi = obj.upper();
  double outside = -1;  // proven lower bound of |F| at a seed outside the covered box
  for (const auto& s : o.seeds) {
    std::vector<double> v = s;
    bool inside = true;
    for (int i = 0; i < n; ++i) {
      v[i] = std::min(std::max(v[i], dlo[i]), dhi[i]);
      inside = inside && res.root_lo[i] <= v[i] && v[i] <= res.root_hi[i];
    }
    Interval at = ev[0]->at_point(v);
    if (inside) offer(at, v);
    else outside = std::max(outside, abs_lower(at));
  }

  const std::vector<std::vector<double>> breaks = obj.breakpoints();
  double next_progress = o.progress_seconds;
  std::priority_queue<Open, std::vector<Open>, Later> open;
  double closed_max = 0;
  auto close = [&](Open&& b) {
    closed_max = std::max(closed_max, b.up);
    if (o.keep_cover) res.leaves.push_back({b.node, std::move(b.lo), std::move(b.hi), b.enc});
  };
  res.tree.push_back({});
  {
    std::vector<Child> root(1);
    root[0].lo = res.root_lo;
    root[0].hi = res.root_hi;
    long node = 0;
    // An odd objective (|F(-v)| = |F(v)|) on a box symmetric about 0: the half v_k <= 0 is the
    // mirror image of the half v_k >= 0, so only the latter is searched; the tree's root is
    // split at v_k = 0 and its lower child is a mirror node, bounded by the other half's leaves.
    const int k = obj.odd_coordinate();
    if (k >= 0 && k < n && mirror_symmetric(res.root_lo, res.root_hi) && res.root_lo[k] < 0) {
      res.tree[0] = {k, 0.0, 1};
      res.tree.push_back({});
      res.tree.back().mirror = true;
      res.tree.push_back({});
      root[0].lo[k] = 0;
      node = 2;
    }
    evaluate(root, ev, -1);
    root[0].enclosure = with_slack(root[0].enclosure);
    res.boxes = 1;
    offer(root[0].at_mid, midpoint(root[0].lo, root[0].hi));
    open.push({abs_upper(root[0].enclosure), node, root[0].lo, root[0].hi, root[0].enclosure, root[0].smear});
  }

  while (!open.empty()) {
    double U = std::max(closed_max, open.top().up);
    if (decide && U <= R) {
      res.decided_below = true;
      break;
    }
    if (decide && best > R) {
      res.decided_above = true;
      break;
    }
    // A decision runs to its verdict, not to the gap. A shard may stop within the gap of a value
    // attained outside its slab: its upper bound then cannot widen the combined gap.
    // (U = inf, an enclosure beyond the doubles, would pass the test inf <= inf.)
    if (!decide && std::isfinite(U) && U - std::max(best, outside) <= o.gap * U) {
      res.gap_reached = true;
      break;
    }
    if (res.boxes >= o.max_boxes) {
      res.budget_hit = true;
      break;
    }
    if ((o.time_limit > 0 && elapsed() > o.time_limit) || (o.deadline && std::chrono::steady_clock::now() >= *o.deadline)) {
      res.time_hit = true;
      break;
    }
    if (o.progress && elapsed() >= next_progress) {
      o.progress({res.boxes, U, std::max(best, 0.0), elapsed()});
      next_progress = elapsed() + o.progress_seconds;
    }
    std::vector<Open> parents;
    std::vector<Child> kids;
    while (!open.empty() && static_cast<int>(parents.size()) < batch) {
      Open b = open.top();
      open.pop();
      int d = bisection_coordinate(b, scale);
      double m = b.lo[d] + 0.5 * (b.hi[d] - b.lo[d]);
      if (auto at = breakpoint_split(b, breaks, scale)) std::tie(d, m) = *at;
      if (!(b.lo[d] < m && m < b.hi[d])) {  // too thin to split: it stays a leaf
        close(std::move(b));
        continue;
      }
      long left = static_cast<long>(res.tree.size());
      res.tree[b.node] = {d, m, left};
      res.tree.push_back({});
      res.tree.push_back({});
      Child lo{b.lo, b.hi, {}, {}, {}}, hi{b.lo, b.hi, {}, {}, {}};
      lo.hi[d] = m;
      hi.lo[d] = m;
      kids.push_back(std::move(lo));
      kids.push_back(std::move(hi));
      parents.push_back(std::move(b));
    }
    evaluate(kids, ev, decide ? std::max(best, R) : best);
    for (Child& c : kids) c.enclosure = with_slack(c.enclosure);
    res.boxes += static_cast<long>(kids.size());
    for (const Child& c : kids) offer(c.at_mid, midpoint(c.lo, c.hi));
    for (std::size_t i = 0; i < kids.size(); ++i) {
      long node = res.tree[parents[i / 2].node].left + static_cast<long>(i % 2);
      Open b{abs_upper(kids[i].enclosure), node, std::move(kids[i].lo), std::move(kids[i].hi), kids[i].enclosure,
             std::move(kids[i].smear)};
      if (b.up <= std::max(best, outside) || (decide && b.up <= R))
        close(std::move(b));
      else
        open.push(std::move(b));
    }
  }
  double U = closed_max;
  while (!open.empty()) {
    Open b = open.top();
    open.pop();
    U = std::max(U, b.up);
    close(std::move(b));
  }
  // Double interval enclosures overflow where U^(j) grows past 1e308 over a box (high orders of
  // steep saturations): no finite upper bound is proven, so there is no certificate to give.
  if (!std::isfinite(U))
    throw BudgetExceeded("the tight search ended (" + std::to_string(res.boxes) + (res.boxes == 1 ? " box" : " boxes") +
                         (res.time_hit ? ", at the time limit" : res.budget_hit ? ", at --max-boxes" : "") +
                         ") with interval enclosures beyond the range of doubles: no finite upper bound is proven" +
                         (res.decided_above ? " (a witness already has |F| = " + std::to_string(best) + " > R: the bound is violated)"
                                            : " (more time or boxes may find one)"));
  if (o.keep_cover)
    std::sort(res.leaves.begin(), res.leaves.end(), [](const BnbLeaf& a, const BnbLeaf& b) { return a.node < b.node; });
  res.upper = Rational(U);
  res.witness = best_at;
  res.seconds = elapsed();
  if (farm) {
    farm->publish(res);
    in_farm.done = true;
  }
  return res;
}
}  // namespace

BnbResult maximize_abs(const TightObjective& obj, const BnbOptions& o) {
  BnbResult res;
  if (BoxFarm* farm = box_farm(); farm && farm->active() && !farm->coordinator()) {
    std::vector<double> lo = o.root_lo.empty() ? obj.lower() : o.root_lo, hi = o.root_hi.empty() ? obj.upper() : o.root_hi;
    res = farm->serve(obj, lo, hi);
  } else {
    res = search(obj, o);
  }
  res.witness_value = obj.exact(res.witness);
  res.lower = res.witness_value.abs_lower();  // |F(witness)| itself when rational
  if (res.lower > res.upper) throw std::logic_error("branch-and-bound: exact witness value above the proven bound");
  return res;
}

}  // namespace pbound
