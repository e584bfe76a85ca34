#include "distributed/mpi_box_farm.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <deque>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "optimize/branch_and_bound.h"

namespace pbound {

namespace {
enum Tag { kBegin = 1, kWork, kResult, kEnd, kStop };

// Leaves per batch (2 boxes each): 8 times a single process's, so that a batch's messages
// cost little against its work even when ranks share cores (benchmarks/mpi_balance.sh).
constexpr int kBatchLeaves = 512;
// A chunk is 1 / (2 ranks) of the boxes not yet handed out, and at least kMinChunk boxes.
constexpr std::size_t kMinChunk = 4;

void send(const std::vector<double>& data, int to, Tag tag) {
  MPI_Send(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, to, tag, MPI_COMM_WORLD);
}

// Waits for a message from `from` with `tag` (MPI_ANY_SOURCE, MPI_ANY_TAG allowed): spins
// briefly, then sleeps 50 us between polls, so that a waiting rank leaves its core to the
// ranks that work when they share cores.
void wait_for(int from, int tag, MPI_Status& status) {
  for (int spins = 0;; ++spins) {
    int flag = 0;
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag) return;
    if (spins > 200) std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}

// Receives the next message from `from` with `tag` (MPI_ANY_SOURCE, MPI_ANY_TAG allowed).
std::vector<double> receive(int from, int tag, MPI_Status& status) {
  wait_for(from, tag, status);
  int count = 0;
  MPI_Get_count(&status, MPI_DOUBLE, &count);
  std::vector<double> data(count);
  MPI_Recv(data.data(), count, MPI_DOUBLE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return data;
}

void put(std::vector<double>& out, const std::vector<double>& v) { out.insert(out.end(), v.begin(), v.end()); }

// Reads doubles in order, checking that the message holds them.
struct Reader {
  const std::vector<double>& d;
  std::size_t at = 0;
  double next() {
    if (at >= d.size()) throw std::logic_error("MPI: a message from another rank is shorter than its contents");
    return d[at++];
  }
  long count() { return static_cast<long>(next()); }
  std::vector<double> many(long n) {
    std::vector<double> v(n);
    for (auto& x : v) x = next();
    return v;
  }
};

// The result of a search, but for the witness's exact value (every rank computes that). Node
// ids and counts are below 2^53, so doubles carry them exactly; the upper bound is a double.
std::vector<double> encode(const BnbResult& r) {
  std::vector<double> out{r.upper.get_d(), static_cast<double>(r.boxes), r.seconds,
                          double(r.gap_reached), double(r.budget_hit), double(r.time_hit),
                          double(r.decided_above), double(r.decided_below), static_cast<double>(r.witness.size())};
  put(out, r.witness);
  out.push_back(static_cast<double>(r.tree.size()));
  for (const BnbNode& n : r.tree) put(out, {double(n.dim), n.at, double(n.left), double(n.mirror)});
  out.push_back(static_cast<double>(r.leaves.size()));
  for (const BnbLeaf& l : r.leaves) {
    out.push_back(static_cast<double>(l.node));
    put(out, l.lo);
    put(out, l.hi);
    put(out, {l.enclosure.lo(), l.enclosure.hi()});
  }
  return out;
}

BnbResult decode(const std::vector<double>& d, const TightObjective& obj, const std::vector<double>& root_lo,
                 const std::vector<double>& root_hi) {
  Reader in{d};
  BnbResult r;
  const long n = obj.dim();
  r.upper = Rational(in.next());
  r.boxes = in.count();
  r.seconds = in.next();
  r.gap_reached = in.next() != 0;
  r.budget_hit = in.next() != 0;
  r.time_hit = in.next() != 0;
  r.decided_above = in.next() != 0;
  r.decided_below = in.next() != 0;
  r.witness = in.many(in.count());
  r.tree.resize(in.count());
  for (BnbNode& node : r.tree) {
    node.dim = static_cast<int>(in.next());
    node.at = in.next();
    node.left = in.count();
    node.mirror = in.next() != 0;
  }
  r.leaves.resize(in.count());
  for (BnbLeaf& l : r.leaves) {
    l.node = in.count();
    l.lo = in.many(n);
    l.hi = in.many(n);
    double lo = in.next(), hi = in.next();
    l.enclosure = Interval(lo, hi);
  }
  r.root_lo = root_lo;
  r.root_hi = root_hi;
  r.domain_lo = obj.lower();
  r.domain_hi = obj.upper();
  return r;
}
}  // namespace

MpiBoxFarm::MpiBoxFarm(int rank, int size) : rank_(rank), size_(size), active_(size > 1), boxes_per_rank_(size, 0) {
  if (const char* k = std::getenv("PBOUND_TEST_KILL_RANK"); k && std::atoi(k) == rank && rank > 0) die_after_chunks_ = 2;
}

void MpiBoxFarm::begin(const std::vector<double>& root_lo, const std::vector<double>& root_hi) {
  std::vector<double> box = root_lo;
  put(box, root_hi);
  for (int r = 1; r < size_; ++r) send(box, r, kBegin);
}

int MpiBoxFarm::batch_leaves() const { return kBatchLeaves; }

void MpiBoxFarm::evaluate(std::vector<BoxEvaluation>& boxes, double level, TightEvaluator& own) {
  // Chunk c is boxes [starts[c], starts[c + 1]).
  std::vector<std::size_t> starts{0};
  while (starts.back() < boxes.size()) {
    const std::size_t left = boxes.size() - starts.back();
    starts.push_back(starts.back() + std::min(left, std::max(kMinChunk, left / (2 * static_cast<std::size_t>(size_)))));
  }
  const int chunks = static_cast<int>(starts.size()) - 1;
  auto first = [&](int c) { return starts[c]; };
  auto last = [&](int c) { return starts[c + 1]; };
  int next = 0, done = 0;
  // Work goes out with MPI_Isend: a large chunk is sent only once the rank receives it, and
  // that rank may itself be sending a result to rank 0 (blocking sends both ways would wait
  // for each other). The messages live until every send completed.
  std::deque<std::vector<double>> sent;
  std::vector<MPI_Request> sending;
  auto hand_out = [&](int to) {
    if (next >= chunks) return;
    std::vector<double> msg{static_cast<double>(next), level};
    for (std::size_t i = first(next); i < last(next); ++i) {
      put(msg, boxes[i].lo);
      put(msg, boxes[i].hi);
    }
    boxes_per_rank_[to] += static_cast<long>(last(next) - first(next));
    sent.push_back(std::move(msg));
    sending.emplace_back();
    MPI_Isend(sent.back().data(), static_cast<int>(sent.back().size()), MPI_DOUBLE, to, kWork, MPI_COMM_WORLD, &sending.back());
    ++next;
  };
  auto take_result = [&](const std::vector<double>& msg, int from) {
    Reader in{msg};
    const int c = static_cast<int>(in.next());
    if (c < 0 || c >= chunks) throw std::logic_error("MPI: rank " + std::to_string(from) + " answered an unknown chunk");
    for (std::size_t i = first(c); i < last(c); ++i) {
      double lo = in.next(), hi = in.next(), mlo = in.next(), mhi = in.next();
      boxes[i].enclosure = Interval(lo, hi);
      boxes[i].at_mid = Interval(mlo, mhi);
      boxes[i].smear = in.many(in.count());
    }
    ++done;
    hand_out(from);
  };
  auto poll = [&] {
    for (;;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &st);
      if (!flag) return;
      take_result(receive(st.MPI_SOURCE, kResult, st), st.MPI_SOURCE);
    }
  };
  for (int round = 0; round < 2; ++round)
    for (int r = 1; r < size_; ++r) hand_out(r);
  while (next < chunks) {  // rank 0's own share, one box at a time, the others served in between
    const int c = next++;
    boxes_per_rank_[0] += static_cast<long>(last(c) - first(c));
    for (std::size_t i = first(c); i < last(c); ++i) {
      evaluate_box(boxes[i], own);
      poll();
    }
    ++done;
  }
  while (done < chunks) {
    MPI_Status st;
    std::vector<double> msg = receive(MPI_ANY_SOURCE, kResult, st);
    take_result(msg, st.MPI_SOURCE);
  }
  // Every chunk was answered, so every send has been received.
  MPI_Waitall(static_cast<int>(sending.size()), sending.data(), MPI_STATUSES_IGNORE);
}

void MpiBoxFarm::publish(const BnbResult& result) {
  for (int r = 1; r < size_; ++r) send({}, r, kEnd);
  std::vector<double> data = encode(result);
  long size = static_cast<long>(data.size());
  MPI_Bcast(&size, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  MPI_Bcast(data.data(), static_cast<int>(size), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

void MpiBoxFarm::abandon() {
  for (int r = 1; r < size_; ++r) send({}, r, kStop);
  active_ = false;  // the others are gone: later searches run on rank 0 alone
}

BnbResult MpiBoxFarm::serve(const TightObjective& obj, const std::vector<double>& root_lo,
                            const std::vector<double>& root_hi) {
  const long n = obj.dim();
  MPI_Status st;
  std::vector<double> msg = receive(0, MPI_ANY_TAG, st);
  if (st.MPI_TAG == kStop) stopped();
  std::vector<double> box = root_lo;
  put(box, root_hi);
  if (st.MPI_TAG != kBegin || msg != box)
    throw std::logic_error("MPI: rank " + std::to_string(rank_) + " is not at the search rank 0 started (the ranks diverged)");
  std::unique_ptr<TightEvaluator> ev = obj.evaluator();
  int chunks_done = 0;
  std::vector<double> result;
  MPI_Request result_sent = MPI_REQUEST_NULL;
  for (;;) {
    msg = receive(0, MPI_ANY_TAG, st);
    if (st.MPI_TAG == kStop) stopped();
    if (st.MPI_TAG == kEnd) break;
    if (st.MPI_TAG != kWork) throw std::logic_error("MPI: unexpected message during a search");
    Reader in{msg};
    std::vector<double> out{in.next()};
    ev->enough_below(in.next());
    while (in.at < msg.size()) {
      BoxEvaluation b;
      b.lo = in.many(n);
      b.hi = in.many(n);
      evaluate_box(b, *ev);
      put(out, {b.enclosure.lo(), b.enclosure.hi(), b.at_mid.lo(), b.at_mid.hi(), static_cast<double>(b.smear.size())});
      put(out, b.smear);
    }
    if (++chunks_done == die_after_chunks_) std::raise(SIGKILL);
    // Sent with MPI_Isend, completed while this rank waits for its next message: a blocking
    // send of a large result would spin until rank 0 takes it, on a core rank 0 may need.
    MPI_Wait(&result_sent, MPI_STATUS_IGNORE);
    result = std::move(out);
    MPI_Isend(result.data(), static_cast<int>(result.size()), MPI_DOUBLE, 0, kResult, MPI_COMM_WORLD, &result_sent);
  }
  MPI_Wait(&result_sent, MPI_STATUS_IGNORE);
  long size = 0;
  MPI_Bcast(&size, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  std::vector<double> data(size);
  MPI_Bcast(data.data(), static_cast<int>(size), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return decode(data, obj, root_lo, root_hi);
}

void MpiBoxFarm::stopped() {
  active_ = false;
  throw FarmStopped{};
}

void MpiBoxFarm::finish() {
  if (!active_) return;
  active_ = false;
  if (rank_ == 0) {
    for (int r = 1; r < size_; ++r) send({}, r, kStop);
    return;
  }
  MPI_Status st;
  receive(0, MPI_ANY_TAG, st);
  if (st.MPI_TAG != kStop) throw std::logic_error("MPI: rank 0 started a search this rank does not make (the ranks diverged)");
}

}  // namespace pbound
