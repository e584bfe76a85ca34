#pragma once
// A command run across the ranks of an MPI job (mpirun, or srun under Slurm): every rank runs
// the same command line; the branch-and-bound's boxes are evaluated by all of them
// (distributed/mpi_box_farm.h); rank 0 alone writes stdout, stderr and output files.
// Started without an MPI launcher, MPI is not initialized and the command runs as one process.
//
// A rank that dies (or a cancelled job) makes the launcher stop the others with SIGTERM: rank
// 0 then prints one line, removes temporary output files and exits with code 1 (the launcher's
// own exit status may be that of the dead rank, e.g. 137 for SIGKILL).
// Environment: PBOUND_MPI_STATS=1 prints the boxes each rank evaluated (stderr, at the end);
// PBOUND_TEST_KILL_RANK=K (tests only) makes rank K >= 1 kill itself with SIGKILL mid-search.
#include <functional>
#include <memory>

namespace pbound {

class MpiBoxFarm;

class MpiSession {
 public:
  // before_exit: called by rank 0 before it exits on SIGTERM (removes temporary outputs).
  MpiSession(int& argc, char**& argv, void (*before_exit)());
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool coordinator() const { return rank_ == 0; }
  // Runs the command; returns rank 0's exit code on rank 0, 0 on the others.
  int run(const std::function<int()>& command);

 private:
  bool started_ = false;
  int rank_ = 0, size_ = 1;
  std::unique_ptr<MpiBoxFarm> farm_;
};

}  // namespace pbound
