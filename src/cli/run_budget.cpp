#include "cli/run_budget.h"

#include <gmp.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <string>
#include <system_error>
#include <thread>

namespace pbound {

namespace {
// Filled before any limit can be reached, so that reporting needs no allocation.
char g_memory_message[256];
char g_time_message[256];
char g_write_message[256];
void (*g_before_exit)() = nullptr;

// The line goes to stderr only if stderr can take it within 100 ms: stderr may be the same
// stalled pipe as stdout (2>&1), and a blocked write would hang the run it ends.
[[noreturn]] void stop_with(const char* message) {
  if (g_before_exit) g_before_exit();
  pollfd err{2, POLLOUT, 0};
  if (::poll(&err, 1, 100) == 1 && (err.revents & POLLOUT)) {
    ssize_t ignored = ::write(2, message, std::strlen(message));
    (void)ignored;
  }
  ::_exit(2);
}

void out_of_memory() { stop_with(g_memory_message); }

std::optional<std::chrono::steady_clock::time_point> g_deadline;
// The watchdog, end_run_budget and end_output_budget take this lock: either the limit stops the
// run before its result is complete, or the result ends the computing limit, never both; the
// same between the writing allowance and the written result.
enum class Phase { Computing, Writing, Done };
std::mutex g_ending;
Phase g_phase = Phase::Computing;
std::chrono::steady_clock::time_point g_writing_since;  // or the last piece stdout took

// The bytes written into stdout that its reader has not taken yet, when stdout is a pipe;
// -1 otherwise.
int unread_in_stdout() {
  int n = 0;
  return ::ioctl(1, FIONREAD, &n) == 0 ? n : -1;
}

void* gmp_alloc(std::size_t n) {
  void* p = std::malloc(n);
  if (!p) out_of_memory();
  return p;
}
void* gmp_realloc(void* old, std::size_t, std::size_t n) {
  void* p = std::realloc(old, n);
  if (!p) out_of_memory();
  return p;
}
void gmp_free(void* p, std::size_t) { std::free(p); }

std::string number(double x) {
  std::string s = std::to_string(x);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

namespace {
// The watchdog: the time limit while computing, then the writing allowance (run_budget.h).
void watch(std::chrono::steady_clock::time_point deadline, std::chrono::steady_clock::duration writing) {
  std::this_thread::sleep_until(deadline);
  {
    std::lock_guard<std::mutex> lock(g_ending);
    if (g_phase == Phase::Computing) stop_with(g_time_message);
  }
  // Writing: what stdout takes renews the allowance. A write into a pipe returns only once
  // all of it is in the pipe, so the bytes the reader has taken from the pipe count too.
  int last_unread = unread_in_stdout();
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(g_ending);
      if (g_phase == Phase::Done) return;
      const auto now = std::chrono::steady_clock::now();
      const int unread = unread_in_stdout();
      if (unread >= 0 && unread < last_unread) g_writing_since = now;
      last_unread = unread;
      if (now >= g_writing_since + writing) stop_with(g_write_message);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}
}  // namespace

void enforce_run_budget(const RunBudget& budget, const char* program, void (*before_exit)()) {
  g_before_exit = before_exit;
  // Memory: never raise a limit the caller already set lower (ulimit -v).
  rlim_t want = static_cast<rlim_t>(budget.max_memory_mib) << 20;
  rlimit rl{};
  long effective_mib = budget.max_memory_mib;
  bool outer_limit = false;
  if (::getrlimit(RLIMIT_AS, &rl) == 0) {
    if (rl.rlim_cur != RLIM_INFINITY && rl.rlim_cur < want) {
      want = rl.rlim_cur;
      effective_mib = static_cast<long>(rl.rlim_cur >> 20);
      outer_limit = true;
    }
    rl.rlim_cur = want;
    if (rl.rlim_max != RLIM_INFINITY && rl.rlim_max < want) rl.rlim_cur = rl.rlim_max;
    ::setrlimit(RLIMIT_AS, &rl);
  }
#ifdef __GLIBC__
  // Each thread's malloc arena reserves 64 MiB of address space; under a small limit those
  // reservations fail and every allocation retries them (runs 10 to 90 times slower): one arena.
  if (effective_mib < 1024) mallopt(M_ARENA_MAX, 1);
#endif
  std::snprintf(g_memory_message, sizeof g_memory_message,
                "%s: error: budget: stopped at the memory limit of %ld MiB (%s); the exact computation this "
                "input asks for is larger (lower p, n or the numbers' sizes, or raise --max-memory)\n",
                program, effective_mib, outer_limit ? "the limit this process was started with" : "--max-memory");
  std::set_new_handler(out_of_memory);
  mp_set_memory_functions(gmp_alloc, gmp_realloc, gmp_free);

  const std::string secs = number(budget.max_seconds);
  std::snprintf(g_time_message, sizeof g_time_message,
                "%s: error: budget: stopped after %s s, the time limit (--max-seconds %s); the computation this "
                "input asks for is larger (lower p, n or the numbers' sizes, or raise --max-seconds)\n",
                program, secs.c_str(), secs.c_str());
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(budget.max_seconds));
  g_deadline = deadline;
  const double allowance = budget.max_seconds > kMinWritingSeconds ? budget.max_seconds : kMinWritingSeconds;
  const std::string wsecs = number(allowance);
  std::snprintf(g_write_message, sizeof g_write_message,
                "%s: error: budget: the result was complete, but stdout took none of it for %s s (is its reader "
                "still reading?)\n",
                program, wsecs.c_str());
  const auto writing = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(allowance));
  // Under a tight inherited limit (ulimit -v) the watchdog's stack may not fit: without it no
  // time limit holds, so the run ends here with the one line.
  try {
    std::thread(watch, deadline, writing).detach();
  } catch (const std::system_error&) {
    std::snprintf(g_time_message, sizeof g_time_message,
                  "%s: error: budget: the memory limit leaves no room for the thread that enforces --max-seconds "
                  "(raise --max-memory or the limit this process was started with)\n",
                  program);
    stop_with(g_time_message);
  }
}

void end_run_budget() {
  std::lock_guard<std::mutex> lock(g_ending);
  if (g_phase != Phase::Computing) return;
  g_phase = Phase::Writing;
  g_writing_since = std::chrono::steady_clock::now();
}

bool write_result(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(1, text.data() + done, std::min<std::size_t>(text.size() - done, 4096));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {  // a non-blocking stdout: wait until it takes more
      pollfd out{1, POLLOUT, 0};
      ::poll(&out, 1, 100);
      continue;
    }
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
    std::lock_guard<std::mutex> lock(g_ending);
    g_writing_since = std::chrono::steady_clock::now();
  }
  return true;
}

void end_output_budget() {
  std::lock_guard<std::mutex> lock(g_ending);
  g_phase = Phase::Done;
}

std::optional<std::chrono::steady_clock::time_point> run_deadline() { return g_deadline; }

}  // namespace pbound
