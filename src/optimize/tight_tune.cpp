#include "optimize/tight_tune.h"

#include <chrono>

namespace pbound {

namespace {
struct Judged {
  TightStatus status;
  std::vector<TightOrder> orders;
};

Judged judge(const ChainCertificate& cert, const Rational& lambda, const TightRequest& req) {
  Judged j;
  j.orders = tight_chain_orders(cert, chain_feedback_at(cert, lambda), req);
  j.status = overall(j.orders);
  return j;
}

const TightOrder* violated_order(const std::vector<TightOrder>& orders) {
  for (const auto& o : orders)
    if (o.status == TightStatus::Violated) return &o;
  return nullptr;
}
}  // namespace

ChainTuneResult tune_chain_tight(const ChainCertificate& cert, const TightRequest& request, double bracket) {
  auto start = std::chrono::steady_clock::now();
  TightRequest req = request;
  req.decide_only = true;
  req.stop_at_violation = true;
  ChainTuneResult res;
  auto refute = [&](const Rational& lambda, const Judged& j) {
    res.refuted = lambda;
    res.refuting = *violated_order(j.orders);
  };

  Judged floor = judge(cert, Rational(1), req);
  ++res.steps;
  if (floor.status == TightStatus::Certified) {
    res.status = TightStatus::Certified;
    res.lambda = 1;
    res.orders = std::move(floor.orders);
    res.at_floor = res.bracket_reached = true;
  } else {
    Rational lo = 1;
    if (floor.status == TightStatus::Violated) refute(lo, floor);
    // The recursion's lambda_min is certified by Assertion 2, so it starts the certified end.
    Rational hi = cert.lambda_min.is_one ? Rational(1) : cert.lambda_min.upper;
    Judged top = judge(cert, hi, req);
    ++res.steps;
    if (top.status == TightStatus::Certified) {
      res.status = TightStatus::Certified;
      res.orders = std::move(top.orders);
      while (Rational((hi - lo) / hi) > Rational(bracket)) {
        Rational mid = round_dyadic(Rational((lo + hi) / 2), 20, Rounding::Nearest);
        if (!(lo < mid && mid < hi)) break;
        Judged m = judge(cert, mid, req);
        ++res.steps;
        if (m.status == TightStatus::Certified) {
          hi = mid;
          res.orders = std::move(m.orders);
        } else {  // UNDECIDED moves the bisection on but refutes nothing: the bracket may stay open
          lo = mid;
          if (m.status == TightStatus::Violated) refute(lo, m);
        }
      }
      res.lambda = hi;
      res.bracket_reached = res.refuted && Rational((hi - *res.refuted) / hi) <= Rational(bracket);
    } else {
      res.status = top.status == TightStatus::Violated ? TightStatus::Violated : TightStatus::Undecided;
      res.orders = std::move(top.orders);
      res.lambda = hi;
    }
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace pbound
