#include "isolated_call.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

// The first byte of the child's stream says what follows.
constexpr char kResult = 'R';  // produce's bytes
constexpr char kError = 'E';   // an envlight::Error: kind, subject, text
constexpr char kOther = 'X';   // another std::exception: its text

// The child's exit statuses: 0 only once its whole stream is written.
constexpr int kChildWroteAll = 0;
constexpr int kChildWriteFailed = 3;

constexpr std::size_t kWriteBuffer = 1 << 16;

void writeAll(int fd, const char* data, std::size_t bytes) {
  while (bytes > 0) {
    const ssize_t n = ::write(fd, data, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(kChildWriteFailed);  // the parent has gone or closed the pipe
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

// The child's whole life: it never returns, and leaves by _exit so that no destructor or
// atexit handler of the parent's state (a GL context, a thread pool) runs twice.
[[noreturn]] void runChild(int fd, pid_t parent, const std::function<void(PipeWriter&)>& produce) {
  // The parent answers Ctrl-C and termination (the CLI cleans up and leaves; the bench
  // finishes its measurement): its handlers must not run here too. The child ends with
  // the parent instead, and must not outlive one that is already gone.
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_IGN);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kChildWriteFailed);
  // Its crash is its own: the parent's crash handlers (a crash reporter's, a fuzzer's
  // that saves the input as a crash of the parent) must not run for it. It dies by the
  // signal, and the parent reports how.
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP}) std::signal(sig, SIG_DFL);
#ifdef ENVLIGHT_ASAN
  __sanitizer_set_death_callback(nullptr);
#endif
  // Only the standard streams and this child's pipe stay open. Another thread's child
  // forked while this pipe existed would hold its write end, and the parent would see
  // no end of the stream until that child ended too. (A kernel without close_range
  // leaves them open: a delay, never a wrong result.)
  if (fd > 3) ::close_range(3, unsigned(fd) - 1, 0);
  ::close_range(unsigned(fd) + 1, ~0u, 0);
  // A reader that crashes must not leave a core file per bad mesh.
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);
  PipeWriter out(fd);
  try {
    // produce writes only once its work is done, so nothing precedes the tag.
    out.value(kResult);
    produce(out);
  } catch (const Error& e) {
    if (out.sentAny()) ::_exit(kChildWriteFailed);  // a result cut short: the parent says so
    PipeWriter failure(fd);
    failure.value(kError);
    failure.value(static_cast<std::int32_t>(e.kind()));
    writeString(failure, e.subject());
    writeString(failure, e.what());
    failure.flush();
    ::_exit(kChildWroteAll);
  } catch (const std::exception& e) {
    if (out.sentAny()) ::_exit(kChildWriteFailed);
    PipeWriter failure(fd);
    failure.value(kOther);
    writeString(failure, e.what());
    failure.flush();
    ::_exit(kChildWroteAll);
  }
  out.flush();
  ::_exit(kChildWroteAll);
}

// Waits for the child; true if it left with status 0, else `fate` says how it died.
bool reap(pid_t child, std::string& fate) {
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) {
      fate = std::string("could not be waited for (") + std::strerror(errno) + ")";
      return false;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kChildWroteAll) return true;
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    fate = "crashed (signal " + std::to_string(sig) + ", " + ::strsignal(sig) + ")";
  } else {
    // A sanitizer ends the process with status 1 where it finds a fault.
    fate = "failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  }
  return false;
}

// The parent's hold on the child: the pipe's read end, closed once, and the process,
// reaped once.
class ChildGuard {
 public:
  ChildGuard(int fd, pid_t pid) : fd_(fd), pid_(pid) {}
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;

  bool finish() {
    if (!done_) {
      ::close(fd_);
      wroteAll_ = reap(pid_, fate);
      done_ = true;
    }
    return wroteAll_;
  }
  ~ChildGuard() { finish(); }

  std::string fate;  // how it died, where it did

 private:
  int fd_;
  pid_t pid_;
  bool done_ = false;
  bool wroteAll_ = false;
};

[[noreturn]] void throwDied(const std::string& path, const std::string& reader,
                            const std::string& fate) {
  throwInputError(path, "cannot read mesh: " + reader + " " + fate +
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
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw StreamEnded{};
    p += n;
    bytes -= std::size_t(n);
  }
}

bool PipeReader::atEnd() {
  char extra;
  for (;;) {
    const ssize_t n = ::read(fd_, &extra, 1);
    if (n < 0 && errno == EINTR) continue;  // a timer's signal (a fuzzer's, a profiler's)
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
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throwRuntimeError(path,
                      std::string("cannot start the mesh reader's process: ") + std::strerror(err));
  }
  if (child == 0) {
    ::close(fds[0]);
    runChild(fds[1], parent, produce);
  }
  ::close(fds[1]);

  // Read the whole stream before waiting: a child blocks on a full pipe until it is read.
  // The guard closes the read end (a child still writing then ends) and reaps the child
  // on every way out, consume's exceptions included.
  ChildGuard guard(fds[0], child);
  PipeReader in(fds[0]);
  char tag = 0;
  std::int32_t kind = 0;
  std::string subject, what;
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
    if (!in.atEnd()) throw PipeReader::StreamEnded{};  // more than was read
  } catch (const PipeReader::StreamEnded&) {
    if (!guard.finish()) throwDied(path, reader, guard.fate);
    throwRuntimeError(path, "the mesh reader's process sent a result of the wrong length");
  }
  // A result followed by a fault (assimp's heap overflows show at its destructor) is not
  // trusted.
  if (!guard.finish()) throwDied(path, reader, guard.fate);
  if (tag == kError) throw Error(static_cast<ErrorKind>(kind), std::move(subject), what);
  if (tag == kOther) throwInputError(path, "cannot read mesh: " + what);
}

}  // namespace envlight::detail
