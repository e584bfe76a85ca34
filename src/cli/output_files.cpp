#include "cli/output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

#include "exact/input_error.h"

namespace pbound {

namespace {
// Held for a whole write_files_atomically; the budget guard takes it before it exits.
std::recursive_mutex& write_lock() {
  static std::recursive_mutex m;
  return m;
}
// Temporary files created and not yet renamed (read by abandon_pending_output).
std::vector<std::string>& pending() {
  static std::vector<std::string> p;
  return p;
}

std::string folder_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
std::string name_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Same file: same device and inode when it exists, else the same canonical folder and name.
bool same_file(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  char* ra = ::realpath(folder_of(a).c_str(), nullptr);
  char* rb = ::realpath(folder_of(b).c_str(), nullptr);
  bool same = ra && rb && std::strcmp(ra, rb) == 0 && name_of(a) == name_of(b);
  std::free(ra);
  std::free(rb);
  return same;
}

// Refuses an unusable path before anything is written (exit code 2).
void check_path(const OutputFile& f) {
  const std::string shown = "'" + echo_input(f.path) + "'";
  if (f.path.empty()) throw InputError(f.option, "the file name is empty");
  if (f.path.back() == '/') throw InputError(f.option, shown + " names a folder, not a file");
  struct stat st;
  if (::stat(f.path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(f.option, shown + " is a folder, not a file");
    if (!S_ISREG(st.st_mode)) throw InputError(f.option, shown + " is not a regular file (a device, a pipe...)");
  }
  struct stat fs;
  const std::string folder = folder_of(f.path);
  if (::stat(folder.c_str(), &fs) != 0 || !S_ISDIR(fs.st_mode))
    throw InputError(f.option, shown + ": the folder '" + echo_input(folder) + "' does not exist");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(f.option, shown + ": the folder '" + echo_input(folder) + "' is not writable");
  // What access() does not say (a name too long, a read-only or virtual file system, root on a
  // folder it may not write): create the temporary file the write will use, and remove it.
  std::string probe = folder + "/." + name_of(f.path) + ".tmp-XXXXXX";
  std::vector<char> buf(probe.begin(), probe.end());
  buf.push_back('\0');
  std::lock_guard<std::recursive_mutex> lock(write_lock());  // a budget stop in between removes it
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) throw InputError(f.option, shown + ": no file can be created there: " + std::string(std::strerror(errno)));
  pending().push_back(buf.data());
  ::close(fd);
  ::unlink(buf.data());
  pending().pop_back();
}

std::string errno_text(int e) { return std::strerror(e); }

mode_t process_umask() {
  static const mode_t mask = [] {
    mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  return mask;
}

// Writes `contents` to a new temporary file beside `path`; returns its name.
std::string write_temporary(const OutputFile& f) {
  std::string tmpl = folder_of(f.path) + "/." + name_of(f.path) + ".tmp-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  int fd = ::mkstemp(buf.data());
  if (fd < 0)
    throw OutputError(f.option + ": cannot create a file beside '" + echo_input(f.path) + "': " + errno_text(errno));
  std::string tmp(buf.data());
  pending().push_back(tmp);
  auto fail = [&](const char* what, int e) {
    throw OutputError(f.option + ": " + what + " '" + echo_input(f.path) + "' failed: " + errno_text(e) +
                      " (nothing was written; an earlier file there is unchanged)");
  };
  const char* p = f.contents.data();
  std::size_t left = f.contents.size();
  while (left > 0) {
    ssize_t w = ::write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      int e = w < 0 ? errno : ENOSPC;
      ::close(fd);
      fail("writing", e);
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) {
    int e = errno;
    ::close(fd);
    fail("writing", e);
  }
  ::fchmod(fd, 0666 & ~process_umask());  // mkstemp makes 0600; give what a plain open would
  if (::close(fd) != 0) fail("closing", errno);
  return tmp;
}
}  // namespace

void abandon_pending_output() {
  std::lock_guard<std::recursive_mutex> lock(write_lock());
  for (const auto& t : pending()) ::unlink(t.c_str());
  pending().clear();
}

void check_output_paths(const std::vector<OutputFile>& files, const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < files.size(); ++i) {
    check_path(files[i]);
    for (const auto& in : inputs)
      if (same_file(files[i].path, in))
        throw InputError(files[i].option, "'" + echo_input(files[i].path) + "' is also an input file; it would be overwritten");
    for (std::size_t k = 0; k < i; ++k)
      if (same_file(files[i].path, files[k].path))
        throw InputError(files[i].option, "'" + echo_input(files[i].path) + "' is named for two outputs");
  }
}

void write_files_atomically(const std::vector<OutputFile>& files, const std::vector<std::string>& inputs) {
  std::lock_guard<std::recursive_mutex> lock(write_lock());
  process_umask();
  check_output_paths(files, inputs);
  std::vector<std::string> tmps;
  try {
    for (const auto& f : files) tmps.push_back(write_temporary(f));
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (::rename(tmps[i].c_str(), files[i].path.c_str()) != 0)
        throw OutputError(files[i].option + ": cannot move the finished file to '" + echo_input(files[i].path) +
                          "': " + errno_text(errno));
      pending().erase(pending().begin());  // renamed: no longer ours to remove
    }
  } catch (...) {
    abandon_pending_output();
    throw;
  }
}

void finish_stdout() {
  std::cout.flush();
  bool failed = !std::cout.good();
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) failed = true;
  if (failed) {
    int e = errno;
    throw OutputError(std::string("stdout: writing the output failed") + (e ? ": " + errno_text(e) : ""));
  }
}

}  // namespace pbound
