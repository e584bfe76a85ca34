#pragma once
// The box farm (optimize/box_farm.h) on MPI: rank 0 coordinates, every rank evaluates.
//
// Protocol (all messages are arrays of doubles, rank 0 <-> rank r):
//   begin   0 -> r  the search's root box; r checks it is the box of its own next search
//   work    0 -> r  [chunk id, level, boxes' lo and hi]       r answers with
//   result  r -> 0  [chunk id, per box: enclosure, at_mid, smear size, smear]
//   end     0 -> r  the search is over; its result follows (MPI_Bcast)
//   stop    0 -> r  the command is over (or rank 0 left a search): r stops
// A batch's boxes are cut into chunks handed out dynamically (guided: each chunk a share of
// what is left, so that a batch needs few messages and its last chunks are small), two in
// flight per rank; rank 0 takes chunks too and evaluates them one box at a time, answering
// the other ranks in between. A rank waiting for a message polls, and sleeps between polls
// once a short spin found nothing (ranks may share cores with others).
#include <vector>

#include "optimize/box_farm.h"

namespace pbound {

// A rank other than 0 was told to stop (rank 0 finished the command, or left a search).
struct FarmStopped {};

class MpiBoxFarm : public BoxFarm {
 public:
  MpiBoxFarm(int rank, int size);
  bool active() const override { return active_; }
  bool coordinator() const override { return rank_ == 0; }
  int batch_leaves() const override;
  void begin(const std::vector<double>& root_lo, const std::vector<double>& root_hi) override;
  void evaluate(std::vector<BoxEvaluation>& boxes, double level, TightEvaluator& own) override;
  void publish(const BnbResult& result) override;
  void abandon() override;
  BnbResult serve(const TightObjective& obj, const std::vector<double>& root_lo,
                  const std::vector<double>& root_hi) override;

  // Rank 0: tells the other ranks that the command is over (once). Others: waits for that
  // (throws std::logic_error if rank 0 starts a search this rank does not make instead).
  void finish();
  // Boxes each rank evaluated (rank 0 only keeps the count).
  const std::vector<long>& boxes_per_rank() const { return boxes_per_rank_; }

 private:
  [[noreturn]] void stopped();
  int rank_, size_;
  bool active_;
  std::vector<long> boxes_per_rank_;
  int die_after_chunks_ = -1;  // test hook: this rank kills itself (PBOUND_TEST_KILL_RANK)
};

}  // namespace pbound
