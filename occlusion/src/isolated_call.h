// Runs a third-party file reader where its faults cannot take the process down.
// assimp 5.2 (the release Debian 12 ships) dereferences null, writes past buffers and
// asserts on some malformed files: fuzz_mesh keeps finding new ones, and each guard in
// mesh_io.cpp only closes the one it names. So mesh_io runs the import in a forked child
// process that sends its result back through a pipe; a child that dies is a bad file,
// reported as Error(Input), and never the caller's crash. Private to occlusion.
//
// The child is forked from a possibly multi-threaded process and runs only the calling
// thread's work: it must not wait on a lock another thread may hold (a thread pool, a GL
// context). glibc's malloc and the C++ runtime reset their own locks across fork; assimp
// takes no other. The child drops every signal handler of the parent's (a fault kills it
// by its signal), ignores SIGINT, SIGTERM and SIGHUP, keeps no fd but its pipe and the
// standard streams, and is killed when the parent ends.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace envlight::detail {

// Buffered writes to the pipe, in the child. A failed write ends the child (status 3):
// the parent then reports a reader that died.
class PipeWriter {
 public:
  explicit PipeWriter(int fd) : fd_(fd) {}
  void write(const void* data, std::size_t bytes);
  void flush();
  bool sentAny() const { return sent_ > 0; }  // bytes have left the buffer

  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    write(&v, sizeof v);
  }
  template <typename T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    write(v.data(), v.size() * sizeof(T));
  }

 private:
  int fd_;
  std::vector<char> buffer_;
  std::size_t sent_ = 0;
};

// Reads the child's result, in the parent. Every read that finds the stream ended early
// throws StreamEnded, which callIsolated turns into the child's fate.
class PipeReader {
 public:
  struct StreamEnded {};

  explicit PipeReader(int fd) : fd_(fd) {}
  void read(void* data, std::size_t bytes);
  bool atEnd();  // no byte is left: the child has closed its end

  template <typename T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    read(&v, sizeof v);
    return v;
  }
  // In chunks, so that memory grows only with bytes that have arrived: a count is never
  // trusted to size an allocation.
  template <typename T>
  void vector(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto count = value<std::uint64_t>();
    constexpr std::uint64_t kChunk = (1u << 20) / sizeof(T) + 1;
    v.clear();
    for (std::uint64_t done = 0; done < count;) {
      const std::uint64_t n = std::min(kChunk, count - done);
      v.resize(done + n);
      read(v.data() + done, n * sizeof(T));
      done += n;
    }
  }

 private:
  int fd_;
};

// Calls produce(writer) in a forked child and consume(reader) here on what it wrote.
// - An envlight::Error the child throws is thrown here with its kind, subject and text.
// - Any other exception there (std::bad_alloc from a count the file declares) is an
//   Error(Input) naming `path`.
// - A child that dies before its stream is whole (a signal, a sanitizer's exit, a result
//   cut short, a fault after produce wrote everything) is an Error(Input) naming `path`,
//   with `reader` (e.g. "assimp") and how it died. A whole stream is trusted even where
//   the child cannot be waited for (a host that ignores SIGCHLD).
// - consume's own exceptions propagate; reading less or more than was sent is an
//   Error(Runtime). The child is always reaped.
// Throws Error(Runtime) if the pipe or the process cannot be made, or if a child whose
// stream is cut short cannot be waited for.
void callIsolated(const std::string& path, const std::string& reader,
                  const std::function<void(PipeWriter&)>& produce,
                  const std::function<void(PipeReader&)>& consume);

}  // namespace envlight::detail
