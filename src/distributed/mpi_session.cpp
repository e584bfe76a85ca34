#include "distributed/mpi_session.h"

#include <fcntl.h>
#include <mpi.h>
#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <string>
#include <system_error>
#include <thread>

#include "distributed/mpi_box_farm.h"

namespace pbound {

namespace {
// Environment variables that MPI launchers set in every process they start.
bool started_by_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void (*g_before_exit)() = nullptr;
int g_rank = 0;

// SIGTERM is the launcher stopping the job (a rank died, or the job was cancelled): handled by
// a thread of its own (sigwait), so that the message and the clean-up are not run inside a
// signal handler.
void watch_for_termination() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);  // before MPI_Init: its threads inherit the mask
  try {
    std::thread([set] {
      int sig = 0;
      sigwait(&set, &sig);
      if (g_rank == 0) {
        static const char msg[] =
            "pbound: error: MPI: the job was stopped before the run ended (a rank died, or the job was cancelled); "
            "no result and no output file were written\n";
        ssize_t ignored = ::write(2, msg, sizeof msg - 1);
        (void)ignored;
        if (g_before_exit) g_before_exit();
        // The launcher forwards stderr through a pipe that it may stop reading once it sees
        // this process end: give it time to read the line first (it sends SIGKILL only after
        // a grace period of its own, about a second for Open MPI).
        ::usleep(200000);
      }
      _exit(1);
    }).detach();
  } catch (const std::system_error&) {  // no room for the thread: SIGTERM keeps its default action
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  }
}

void silence_output() {
  std::cout.flush();
  int null = ::open("/dev/null", O_WRONLY);
  if (null < 0) return;
  ::dup2(null, 1);
  ::dup2(null, 2);
  ::close(null);
}
}  // namespace

MpiSession::MpiSession(int& argc, char**& argv, void (*before_exit)()) {
  if (!started_by_mpi_launcher()) return;
  g_before_exit = before_exit;
  watch_for_termination();
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started_ = true;
  // PMPI_: Ipopt's sequential MUMPS (libmumps_seq) exports stand-ins for MPI_Init,
  // MPI_Comm_rank, MPI_Finalize and MPI_Wtime (rank 0 always, no-op finalize) that come before
  // Open MPI's in the link order; the profiling names are Open MPI's alone.
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  g_rank = rank_;
  if (rank_ != 0) silence_output();
  farm_ = std::make_unique<MpiBoxFarm>(rank_, size_);
  set_box_farm(farm_.get());
}

MpiSession::~MpiSession() {
  if (!started_) return;
  set_box_farm(nullptr);
  PMPI_Finalize();
}

int MpiSession::run(const std::function<int()>& command) {
  if (!started_) return command();
  int code = 0;
  try {
    code = command();
    farm_->finish();
  } catch (const FarmStopped&) {
    return 0;  // rank 0 ended the command (and reports how)
  }
  if (rank_ != 0) return 0;
  if (std::getenv("PBOUND_MPI_STATS") && size_ > 1) {
    const std::vector<long>& b = farm_->boxes_per_rank();
    const double mean = std::accumulate(b.begin(), b.end(), 0.0) / static_cast<double>(b.size());
    std::string line = "pbound: mpi: " + std::to_string(size_) + " ranks, boxes evaluated per rank:";
    for (long x : b) line += " " + std::to_string(x);
    char ratio[64];
    std::snprintf(ratio, sizeof ratio, " (max/mean %.3f)", mean > 0 ? *std::max_element(b.begin(), b.end()) / mean : 0.0);
    std::cerr << line << ratio << "\n";
  }
  return code;
}

}  // namespace pbound
