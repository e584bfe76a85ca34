#include "optimize/tight_tune.h"
#include "exact/rational_convert.h"

#include <chrono>
#include <optional>

namespace pbound {

namespace {
struct Judged {
  TightStatus status;
  std::vector<TightOrder> orders;
};

// The progress lines of a trial name its gain.
TightRequest labelled(const TightRequest& req, const std::string& gain, const Rational& value) {
  TightRequest r = req;
  r.progress_label = req.progress_label + gain + " = " + readable_decimal(value, 10) + ", ";
  return r;
}

Judged judge(const ChainCertificate& cert, const Rational& lambda, const TightRequest& req) {
  Judged j;
  j.orders = tight_chain_orders(cert, chain_feedback_at(cert, lambda), labelled(req, "lambda", lambda));
  j.status = overall(j.orders);
  return j;
}
Judged judge(const SkewCertificate& cert, const Rational& beta, const TightRequest& req) {
  Judged j;
  j.orders = tight_skew_orders(cert, beta, labelled(req, "beta", beta));
  j.status = overall(j.orders);
  return j;
}

const TightOrder* violated_order(const std::vector<TightOrder>& orders) {
  for (const auto& o : orders)
    if (o.status == TightStatus::Violated) return &o;
  return nullptr;
}

// The run's overall deadline has passed: the bisection stops with what it has proven.
bool out_of_time(const TightRequest& req) { return req.bnb.deadline && std::chrono::steady_clock::now() >= *req.bnb.deadline; }
}  // namespace

TightRequest decision_request(const TightRequest& request) {
  TightRequest req = request;
  req.decide_only = true;
  req.stop_at_violation = true;
  return req;
}

TightTuneResult tune_chain_tight(const ChainCertificate& cert, const TightRequest& request, double bracket) {
  auto start = std::chrono::steady_clock::now();
  const TightRequest req = decision_request(request);
  TightTuneResult res;
  auto refute = [&](const Rational& lambda, const Judged& j) {
    res.refuted = lambda;
    res.refuting = *violated_order(j.orders);
  };

  Judged floor = judge(cert, Rational(1), req);
  ++res.steps;
  if (floor.status != TightStatus::Certified && out_of_time(req)) {
    if (floor.status == TightStatus::Violated) refute(Rational(1), floor);
    res.orders = std::move(floor.orders);
    res.gain = 1;
    res.stopped_by_budget = true;
  } else if (floor.status == TightStatus::Certified) {
    res.status = TightStatus::Certified;
    res.gain = 1;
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
        if (out_of_time(req)) {
          res.stopped_by_budget = true;
          break;
        }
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
      res.gain = hi;
      res.bracket_reached = res.refuted && Rational((hi - *res.refuted) / hi) <= Rational(bracket);
    } else {
      res.status = top.status == TightStatus::Violated ? TightStatus::Violated : TightStatus::Undecided;
      res.orders = std::move(top.orders);
      res.gain = hi;
      res.stopped_by_budget = out_of_time(req);
    }
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

TightTuneResult tune_skew_tight(const SkewCertificate& cert, const TightRequest& request, double bracket) {
  auto start = std::chrono::steady_clock::now();
  const TightRequest req = decision_request(request);
  TightTuneResult res;
  Rational lo = cert.beta_max.lower;  // certified by the hemisphere certificate (Theorem 2)
  Judged base = judge(cert, lo, req);
  ++res.steps;
  res.orders = std::move(base.orders);
  res.gain = lo;
  if (base.status != TightStatus::Certified) {
    res.status = base.status;
    res.stopped_by_budget = out_of_time(req);
  } else {
    res.status = TightStatus::Certified;
    // A refuted beta above: double until one order is VIOLATED (at most 2^12 times beta_max).
    std::optional<Rational> hi;
    Rational b = lo;
    for (int k = 0; k < 12 && !hi && !(res.stopped_by_budget = out_of_time(req)); ++k) {
      b *= 2;
      Judged m = judge(cert, b, req);
      ++res.steps;
      if (m.status == TightStatus::Certified) {
        lo = b;
        res.orders = std::move(m.orders);
      } else {
        hi = b;
        if (m.status == TightStatus::Violated) {
          res.refuted = b;
          res.refuting = *violated_order(m.orders);
        }
      }
    }
    while (hi && Rational((*hi - lo) / lo) > Rational(bracket)) {
      if (out_of_time(req)) {
        res.stopped_by_budget = true;
        break;
      }
      Rational mid = round_dyadic(Rational((lo + *hi) / 2), 24, Rounding::Nearest);
      if (!(lo < mid && mid < *hi)) break;
      Judged m = judge(cert, mid, req);
      ++res.steps;
      if (m.status == TightStatus::Certified) {
        lo = mid;
        res.orders = std::move(m.orders);
      } else {  // UNDECIDED moves the bisection on but refutes nothing
        hi = mid;
        if (m.status == TightStatus::Violated) {
          res.refuted = mid;
          res.refuting = *violated_order(m.orders);
        }
      }
    }
    res.gain = lo;
    res.bracket_reached = res.refuted && Rational((*res.refuted - lo) / lo) <= Rational(bracket);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace pbound
