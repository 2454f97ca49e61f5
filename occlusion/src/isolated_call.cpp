#include "isolated_call.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <new>

#include "envlight/core/error.h"

#if defined(__SANITIZE_ADDRESS__)
#define ENVLIGHT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ENVLIGHT_ASAN 1
#endif
#endif
#ifdef ENVLIGHT_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace envlight::detail {

namespace {

// The child's stream: a tag, what the tag says, then kDone. Only a stream that ends in
// kDone is whole: it is trusted whatever the wait says (a host that ignores SIGCHLD
// leaves nothing to wait for), and anything short of it is a death.
constexpr char kResult = 'R';  // produce's bytes
constexpr char kError = 'E';   // an envlight::Error: kind, subject, text
constexpr char kOther = 'X';   // another std::exception: its text
constexpr char kDone = 'D';

// The child's exit status where it gives up: a write failed (the parent stopped
// reading), or something not an exception of std:: escaped produce.
constexpr int kChildGaveUp = 3;

constexpr std::size_t kWriteBuffer = 1 << 16;
constexpr unsigned kMaxFdsClosedByHand = 1u << 16;

void writeAll(int fd, const char* data, std::size_t bytes) {
  while (bytes > 0) {
    const ssize_t n = ::write(fd, data, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(kChildGaveUp);  // the parent has gone or closed the pipe
    data += n;
    bytes -= std::size_t(n);
  }
}

void writeString(PipeWriter& out, const std::string& s) {
  out.value<std::uint64_t>(s.size());
  out.write(s.data(), s.size());
}

std::string readString(PipeReader& in) {
  std::vector<char> chars;
  in.vector(chars);
  return std::string(chars.begin(), chars.end());
}

// Only the standard streams and the child's pipe stay open. Another thread's child forked
// while a pipe of this parent existed would hold its write end, and the parent would not
// see its stream end until that child ended too.
void closeInheritedFds(int keep) {
  const unsigned k = unsigned(keep);
  bool closed = (k <= 3 || ::close_range(3, k - 1, 0) == 0) && ::close_range(k + 1, ~0u, 0) == 0;
  if (closed) return;
  // A kernel before 5.9 has no close_range: by hand, up to the fd limit.
  rlimit limit{};
  ::getrlimit(RLIMIT_NOFILE, &limit);
  const unsigned last = unsigned(std::min<rlim_t>(limit.rlim_cur, kMaxFdsClosedByHand));
  for (unsigned f = 3; f < last; ++f) {
    if (f != k) ::close(int(f));
  }
}

// The child's signals. Any handler the parent installed is the parent's: the CLI's
// clean-up on Ctrl-C, a crash reporter's, a fuzzer's (which would save the input as a
// crash of the parent). A fault kills the child by its signal, for the parent to report;
// interrupts are the parent's to answer, and the child ends with it instead. SIGPIPE is
// ignored so that a parent that stopped reading ends the child by a failed write.
void resetSignals(pid_t parent) {
  for (int sig = 1; sig < NSIG; ++sig) {
    if (sig == SIGKILL || sig == SIGSTOP) continue;
    struct sigaction now {};
    if (::sigaction(sig, nullptr, &now) != 0) continue;
    const bool handled =
        (now.sa_flags & SA_SIGINFO) || (now.sa_handler != SIG_DFL && now.sa_handler != SIG_IGN);
    if (handled) std::signal(sig, SIG_DFL);
  }
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) std::signal(sig, SIG_IGN);
#ifdef ENVLIGHT_ASAN
  __sanitizer_set_death_callback(nullptr);  // the fuzzer's, which saves a crash artifact
#endif
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kChildGaveUp);  // the parent is already gone
}

// A failure in the child as its stream: the tag, then `fields`, then kDone.
template <typename Fields>
[[noreturn]] void sendFailure(int fd, char tag, const Fields& fields) {
  PipeWriter failure(fd);
  failure.value(tag);
  fields(failure);
  failure.value(kDone);
  failure.flush();
  ::_exit(0);
}

// The child's whole life. It never returns or throws: it leaves by _exit, so that no
// destructor or atexit handler of the parent's state (a GL context, a thread pool, a
// test runner) runs in it. `mask` is the parent's signal mask, blocked across the fork.
[[noreturn]] void runChild(int fd, pid_t parent, const sigset_t& mask,
                           const std::function<void(PipeWriter&)>& produce) noexcept {
  resetSignals(parent);
  ::pthread_sigmask(SIG_SETMASK, &mask, nullptr);
  closeInheritedFds(fd);
  const rlimit noCore{0, 0};  // a reader that crashes leaves no core file per bad mesh
  ::setrlimit(RLIMIT_CORE, &noCore);
  try {
    PipeWriter out(fd);
    try {
      out.value(kResult);  // produce writes only once its work is done: nothing precedes
      produce(out);
    } catch (const Error& e) {
      if (out.sentAny()) ::_exit(kChildGaveUp);  // a result cut short: the parent says so
      sendFailure(fd, kError, [&](PipeWriter& w) {
        w.value(static_cast<std::int32_t>(e.kind()));
        writeString(w, e.subject());
        writeString(w, e.what());
      });
    } catch (const std::exception& e) {
      if (out.sentAny()) ::_exit(kChildGaveUp);
      sendFailure(fd, kOther, [&](PipeWriter& w) { writeString(w, e.what()); });
    }
    out.value(kDone);
    out.flush();
    ::_exit(0);
  } catch (...) {  // a handler's own bad_alloc, or a throw of something not std::
    ::_exit(kChildGaveUp);
  }
}

// How the child ended, once waited for.
struct Fate {
  bool known = false;  // false: it could not be waited for (`how` says why)
  bool exitedZero = false;
  std::string how;  // "crashed (signal ...)", "failed (exit status ...)"
};

Fate reap(pid_t child) {
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) return {false, false, std::strerror(errno)};
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {true, true, {}};
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return {true, false, "crashed (signal " + std::to_string(sig) + ", " + ::strsignal(sig) + ")"};
  }
  // A sanitizer ends the process with status 1 where it finds a fault.
  return {true, false, "failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")"};
}

// The parent's hold on the child: the pipe's read end, closed once, and the process,
// reaped once.
class ChildGuard {
 public:
  ChildGuard(int fd, pid_t pid) : fd_(fd), pid_(pid) {}
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;
  ~ChildGuard() { finish(); }

  // Closes the pipe (a child still writing then ends) and waits for the child.
  const Fate& finish() {
    if (!done_) {
      ::close(fd_);
      fate_ = reap(pid_);
      done_ = true;
    }
    return fate_;
  }

 private:
  int fd_;
  pid_t pid_;
  bool done_ = false;
  Fate fate_;
};

// The stream ended before kDone: the child died, and how it died is the file's error.
[[noreturn]] void throwCutShort(const std::string& path, const std::string& reader,
                                const Fate& fate) {
  if (!fate.known) {
    throwRuntimeError(path,
                      "the mesh reader's process sent no whole result and could not be "
                      "waited for (" +
                          fate.how + ")");
  }
  if (fate.exitedZero) {
    throwRuntimeError(path, "the mesh reader's process sent a result of the wrong length");
  }
  throwInputError(path, "cannot read mesh: " + reader + " " + fate.how +
                            " on this file, which is malformed or uses a feature " + reader +
                            " mishandles");
}

}  // namespace

void PipeWriter::write(const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  if (buffer_.size() + bytes > kWriteBuffer) {
    flush();
    if (bytes > kWriteBuffer) {
      sent_ += bytes;
      writeAll(fd_, p, bytes);
      return;
    }
  }
  buffer_.insert(buffer_.end(), p, p + bytes);
}

void PipeWriter::flush() {
  sent_ += buffer_.size();
  writeAll(fd_, buffer_.data(), buffer_.size());
  buffer_.clear();
}

void PipeReader::read(void* data, std::size_t bytes) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::read(fd_, p, bytes);
    if (n < 0 && errno == EINTR) continue;  // a timer's signal (a fuzzer's, a profiler's)
    if (n <= 0) throw StreamEnded{};
    p += n;
    bytes -= std::size_t(n);
  }
}

bool PipeReader::atEnd() {
  char extra;
  for (;;) {
    const ssize_t n = ::read(fd_, &extra, 1);
    if (n < 0 && errno == EINTR) continue;
    return n == 0;
  }
}

void callIsolated(const std::string& path, const std::string& reader,
                  const std::function<void(PipeWriter&)>& produce,
                  const std::function<void(PipeReader&)>& consume) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throwRuntimeError(
        path, std::string("cannot make a pipe for the mesh reader: ") + std::strerror(errno));
  }
  // Signals stay blocked across the fork, so that none reaches the child before it has
  // dropped the parent's handlers (resetSignals).
  sigset_t all, mask;
  ::sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &mask);
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    runChild(fds[1], parent, mask, produce);
  }
  const int forkError = errno;
  ::pthread_sigmask(SIG_SETMASK, &mask, nullptr);
  ::close(fds[1]);
  if (child < 0) {
    ::close(fds[0]);
    throwRuntimeError(
        path, std::string("cannot start the mesh reader's process: ") + std::strerror(forkError));
  }

  // Read the whole stream before waiting: a child blocks on a full pipe until it is read.
  // The guard closes the read end and reaps the child on every way out, consume's
  // exceptions included.
  ChildGuard guard(fds[0], child);
  PipeReader in(fds[0]);
  char tag = 0;
  std::int32_t kind = 0;
  std::string subject, what;
  bool whole = false;
  try {
    tag = in.value<char>();
    if (tag == kError) {
      kind = in.value<std::int32_t>();
      subject = readString(in);
      what = readString(in);
    } else if (tag == kOther) {
      what = readString(in);
    } else if (tag == kResult) {
      consume(in);
    } else {
      throw PipeReader::StreamEnded{};
    }
    whole = in.value<char>() == kDone && in.atEnd();
  } catch (const PipeReader::StreamEnded&) {
    throwCutShort(path, reader, guard.finish());
  }
  // Bytes left after what consume read, or before kDone, are the parent's misreading,
  // whatever became of the child once the pipe closed.
  guard.finish();
  const bool knownKind = kind >= 0 && kind <= static_cast<std::int32_t>(ErrorKind::Runtime);
  if (!whole || !knownKind)
    throwRuntimeError(path, "the mesh reader's process sent a result of the wrong length");
  if (tag == kError) throw Error(static_cast<ErrorKind>(kind), std::move(subject), what);
  if (tag == kOther) throwInputError(path, "cannot read mesh: " + what);
}

}  // namespace envlight::detail
