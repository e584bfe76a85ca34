#include "optimize/tight_certify.h"

#include <chrono>
#include <stdexcept>
#include <tuple>

#include "optimize/sup_search.h"
#include "optimize/tight_chain.h"
#include "optimize/tight_skew.h"
#include "certify/hemisphere_field.h"
#include <functional>

namespace pbound {

std::string status_name(TightStatus s) {
  switch (s) {
    case TightStatus::Certified: return "CERTIFIED";
    case TightStatus::Violated: return "VIOLATED";
    default: return "UNDECIDED";
  }
}

ChainFeedback chain_feedback_at(const ChainCertificate& cert, const Rational& lambda) {
  return chain_feedback(cert.problem.sigma, cert.constants.sigma, cert.problem.mu_max, cert.problem.R[0], lambda);
}

std::vector<Rational> saturation_ends(const ChainCertificate& cert) {
  std::vector<Rational> S;
  for (const auto& sp : cert.constants.sigma) S.push_back(sp.S);
  return S;
}

namespace {
// Decided exactly: upper and R are rationals, and an algebraic witness value is compared with
// R exactly; when it is above R, lower is raised to a rational in (R, |value|] to show it.
TightStatus verdict(BnbResult& r, const Rational& R) {
  if (r.upper <= R) return TightStatus::Certified;
  if (r.lower > R) return TightStatus::Violated;
  if (!r.witness_value.is_rational() && r.witness_value.compare_abs(R) > 0) {
    r.lower = r.witness_value.abs_lower_above(R);
    return TightStatus::Violated;
  }
  return TightStatus::Undecided;
}

// Seeds of the lower bound: the sup search's witness of each order (index j - 1), as
// saturation arguments. One search covers every order.
std::vector<std::vector<double>> seeds(const ChainTightObjective& obj, long evals) {
  std::vector<std::vector<double>> out;
  if (evals <= 0) return out;
  SearchOptions so;
  so.max_evals = evals;
  so.starts = 2;
  SearchReport rep = search_sup(obj.loop(), obj.box(), so);
  for (const auto& o : rep.orders) {
    std::vector<double> w;
    if (!o.witness.empty()) {
      w.resize(obj.dim());
      obj.box().arguments(o.witness.data(), w.data());
    }
    out.push_back(w);
  }
  return out;
}
}  // namespace

namespace {
using ObjectiveFor = std::function<std::unique_ptr<TightObjective>(int order)>;

constexpr long kShardWarmUpBoxes = 3000;

// Orders first..last: seeds[j] (may be empty) seeds order j, R[j] is its bound, exact[j] the
// exact certificate's bound at the same gain.
std::vector<TightOrder> tight_orders(const ObjectiveFor& make, int first, int last, const std::vector<Rational>& R,
                                     const std::vector<std::vector<double>>& seeds, const std::vector<ExactOrderBound>& exact,
                                     const TightRequest& req) {
  std::vector<TightOrder> out;
  for (int j = first; j <= last; ++j) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<TightObjective> obj = make(j);
    TightOrder t;
    t.order = j;
    t.R = R[j];
    t.exact = exact.at(j);
    if (req.decide_only && t.exact->holds && !req.bnb.keep_cover) {  // the verdict is known: no search
      t.searched = false;
      t.bnb.upper = t.exact->upper;
      out.push_back(std::move(t));
      continue;
    }
    BnbOptions o = req.bnb;
    long warm_boxes = 0;
    double warm_seconds = 0;
    if (j < static_cast<int>(seeds.size()) && !seeds[j].empty()) o.seeds.push_back(seeds[j]);
    if (req.shard) {
      // A short run over the whole domain first: its witness, a state that is usually outside
      // the slab, prunes the slab's boxes below the sup over all slabs (orders the sup search
      // does not seed, such as a skew system's amplitude, would otherwise run the slab to its
      // own gap, which near an edge of the domain can be much harder than the whole problem).
      BnbOptions warm = o;
      warm.keep_cover = false;
      warm.max_boxes = std::min(o.max_boxes, kShardWarmUpBoxes);
      warm.gap = std::max(o.gap, 0.05);
      BnbResult w = maximize_abs(*obj, warm);
      o.seeds.push_back(w.witness);
      warm_boxes = w.boxes;
      warm_seconds = w.seconds;
      std::tie(o.root_lo, o.root_hi) = shard_box(obj->lower(), obj->upper(), *req.shard);
    }
    if (req.decide_only) o.threshold = t.R;
    if (req.progress) {
      const std::string what = req.progress_label + "U^(" + std::to_string(j) + ")";
      o.progress = [&req, what](const BnbProgress& p) { req.progress(what, p); };
    }
    t.bnb = maximize_abs(*obj, o);
    t.bnb.boxes += warm_boxes;  // the order's work includes its warm-up
    t.bnb.seconds += warm_seconds;
    t.status = verdict(t.bnb, t.R);
    // At the gap the bound may still straddle R_j: refine towards the verdict with the budget left
    // (unless the exact certificate already decides it).
    if (t.status == TightStatus::Undecided && !req.decide_only && t.bnb.gap_reached && !t.exact->holds) {
      t.upper_at_gap = t.bnb.upper;
      t.boxes_at_gap = t.bnb.boxes;
      o.threshold = t.R;
      o.max_boxes = std::max(1L, req.bnb.max_boxes - t.bnb.boxes);
      o.seeds.push_back(t.bnb.witness);
      BnbResult d = maximize_abs(*obj, o);
      if (verdict(d, t.R) != TightStatus::Undecided) {
        d.boxes += t.bnb.boxes;
        d.seconds += t.bnb.seconds;
        t.bnb = std::move(d);
        t.status = verdict(t.bnb, t.R);
      }
    }
    t.witness_state = obj->state(t.bnb.witness);
    if (const auto* sk = dynamic_cast<const SkewTightObjective*>(obj.get())) t.witness_point = sk->hemisphere_point(t.bnb.witness);
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.push_back(std::move(t));
    if (req.stop_at_violation && out.back().status == TightStatus::Violated) break;
  }
  return out;
}
}  // namespace

std::vector<TightOrder> tight_chain_orders(const ChainCertificate& cert, const ChainFeedback& f, const TightRequest& req) {
  const int p = cert.problem.p;
  std::vector<Rational> S = saturation_ends(cert), R(p + 1);
  for (int j = 1; j <= p; ++j) R[j] = bound_for_order(cert.problem, j);
  std::vector<std::vector<double>> found = seeds(ChainTightObjective(f, S, p, p), req.seed_evals);
  found.insert(found.begin(), std::vector<double>{});  // index by order
  return tight_orders([&](int j) { return std::make_unique<ChainTightObjective>(f, S, p, j); }, 1, p, R, found,
                      chain_exact_bounds(cert, f.lambda), req);
}

std::vector<TightOrder> tight_skew_orders(const SkewCertificate& cert, const Rational& beta, const TightRequest& req) {
  const int p = cert.problem.p;
  std::vector<std::vector<double>> found(p + 1);
  if (req.seed_evals > 0) {  // the sup search over the compactified state space, mapped onto the hemisphere
    SearchOptions so;
    so.max_evals = req.seed_evals;
    so.starts = 2;
    SearchReport rep = search_sup(skew_closed_loop(cert.problem, beta), Compactified{cert.field.n}, so);
    for (const auto& o : rep.orders)
      if (!o.witness.empty() && o.order <= p) found[o.order] = hemisphere_point(cert.field, o.witness);
  }
  return tight_orders([&](int j) { return std::make_unique<SkewTightObjective>(cert, beta, j); }, 0, p, cert.problem.R,
                      found, skew_exact_bounds(cert, beta), req);
}

TightStatus combined_status(const TightOrder& t) {
  const bool exact_holds = t.exact && t.exact->holds;
  if (t.status == TightStatus::Violated && exact_holds)  // two proven bounds cannot disagree
    throw std::logic_error("order " + std::to_string(t.order) + ": an exact witness exceeds R_j although the " + t.exact->source +
                           " certificate proves the bound");
  return exact_holds ? TightStatus::Certified : t.status;
}

Rational combined_upper(const TightOrder& t) {
  if (!t.searched) return t.exact->upper;
  return t.exact && t.exact->upper < t.bnb.upper ? t.exact->upper : t.bnb.upper;
}

TightStatus overall(const std::vector<TightOrder>& orders) {
  bool all = true;
  for (const auto& o : orders) {
    TightStatus s = combined_status(o);
    if (s == TightStatus::Violated) return TightStatus::Violated;
    if (s != TightStatus::Certified) all = false;
  }
  return all ? TightStatus::Certified : TightStatus::Undecided;
}

}  // namespace pbound
