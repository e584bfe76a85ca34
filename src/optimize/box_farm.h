#pragma once
// Where the branch-and-bound (optimize/branch_and_bound.h) has its boxes evaluated when the
// search runs across processes: a coordinator keeps the search loop and the tree and hands the
// boxes of each batch out to every process, itself included; the others only evaluate boxes.
// Every process builds the same objectives from the same command line and makes the same
// calls to maximize_abs, and every search's result is sent from the coordinator to all, so
// that all processes take the same path through a command. The batches (batch_leaves(), the
// same for any number of processes, larger than a single process's so that a batch's
// messages cost little against its work) and the order in which results are merged do not
// depend on the number of processes, so neither do the cover, the bounds and the witness (only
// a time limit makes a run depend on the machine). No result from another process is trusted:
// a proof log's every leaf is re-checked.
#include <vector>

#include "interval/interval.h"
#include "optimize/tight_objective.h"

namespace pbound {

struct BnbResult;

// One box to evaluate, and what TightEvaluator::enclose and last_smear give on it.
struct BoxEvaluation {
  std::vector<double> lo, hi;
  Interval enclosure, at_mid;
  std::vector<double> smear;  // empty: no gradient at hand
};

// Evaluates `box` with `ev` (the same on every process).
void evaluate_box(BoxEvaluation& box, TightEvaluator& ev);

class BoxFarm {
 public:
  virtual ~BoxFarm() = default;
  // False once the other processes are gone (then the coordinator searches alone).
  virtual bool active() const = 0;
  virtual bool coordinator() const = 0;
  // Open leaves bisected per batch (a single process bisects 64).
  virtual int batch_leaves() const = 0;

  // Coordinator: a search over [root_lo, root_hi] starts.
  virtual void begin(const std::vector<double>& root_lo, const std::vector<double>& root_hi) = 0;
  // Coordinator: evaluates every box (its own share with `own`), after enough_below(level).
  virtual void evaluate(std::vector<BoxEvaluation>& boxes, double level, TightEvaluator& own) = 0;
  // Coordinator: the search ended with `result` (upper a double); every process receives it.
  virtual void publish(const BnbResult& result) = 0;
  // Coordinator: the search was left by an exception; the other processes stop.
  virtual void abandon() = 0;

  // Other processes: evaluate boxes of the search over [root_lo, root_hi] until it ends, and
  // return its result (everything but the witness's exact value, which the caller computes).
  virtual BnbResult serve(const TightObjective& obj, const std::vector<double>& root_lo,
                          const std::vector<double>& root_hi) = 0;
};

// The process's farm (null: the search runs in this process alone, on its threads).
BoxFarm* box_farm();
void set_box_farm(BoxFarm* farm);

}  // namespace pbound
