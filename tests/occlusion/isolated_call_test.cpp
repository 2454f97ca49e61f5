// The child process mesh_io runs assimp in (isolated_call.h): results come back whole,
// errors with their kind, and every way the child can die is an Input error naming the
// file, with the child reaped.
#include "isolated_call.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <numeric>

#include "envlight/core/error.h"
#include "tests/test_paths.h"

namespace envlight::detail {
namespace {

const std::string kPath = "scene.gltf";

// The error callIsolated throws, or a failure if it returns.
Error isolatedError(
    const std::function<void(PipeWriter&)>& produce,
    const std::function<void(PipeReader&)>& consume = [](PipeReader&) {}) {
  try {
    callIsolated(kPath, "the reader", produce, consume);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "callIsolated returned";
  return Error(ErrorKind::Runtime, "", "");
}

// No child is left to reap: every one callIsolated started has been waited for.
void expectNoChildLeft() {
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(IsolatedCall, AResultLargerThanThePipeComesBackWhole) {
  std::vector<float> sent(3'000'000);  // 12 MB, past any pipe buffer
  std::iota(sent.begin(), sent.end(), 0.0f);
  std::vector<float> received;
  int tail = 0;
  callIsolated(
      kPath, "the reader",
      [&](PipeWriter& out) {
        out.vector(sent);
        out.value(42);
      },
      [&](PipeReader& in) {
        in.vector(received);
        tail = in.value<int>();
      });
  EXPECT_EQ(received, sent);
  EXPECT_EQ(tail, 42);
  expectNoChildLeft();
}

TEST(IsolatedCall, TheChildKeepsOnlyTheStandardStreamsAndItsPipe) {
  // A file the parent holds open (in a threaded caller: another child's pipe).
  const std::filesystem::path held = test::scratchDir() / "held-by-the-parent";
  std::ofstream(held) << "x";
  const int extra = ::open(held.c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(extra, 0);
  std::vector<char> listing;
  callIsolated(
      kPath, "the reader",
      [](PipeWriter& out) {
        std::string targets;  // what each of the child's fds refers to, one a line
        for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
          std::error_code ec;
          targets += entry.path().filename().string() + " " +
                     std::filesystem::read_symlink(entry.path(), ec).string() + "\n";
        }
        out.vector(std::vector<char>(targets.begin(), targets.end()));
      },
      [&](PipeReader& in) { in.vector(listing); });
  ::close(extra);
  const std::string targets(listing.begin(), listing.end());
  EXPECT_EQ(targets.find(held.string()), std::string::npos) << targets;
  // 0-2, the pipe and the listing's own fd.
  EXPECT_EQ(std::count(targets.begin(), targets.end(), '\n'), 5) << targets;
  EXPECT_NE(targets.find("pipe:"), std::string::npos) << targets;
}

TEST(IsolatedCall, TheChildsErrorKeepsItsKindSubjectAndText) {
  const Error e =
      isolatedError([](PipeWriter&) { throw Error(ErrorKind::Usage, "--frame", "frame 9 of 3"); });
  EXPECT_EQ(e.kind(), ErrorKind::Usage);
  EXPECT_EQ(e.subject(), "--frame");
  EXPECT_STREQ(e.what(), "frame 9 of 3");
  expectNoChildLeft();
}

TEST(IsolatedCall, AnotherExceptionInTheChildIsAnInputError) {
  const Error e = isolatedError([](PipeWriter&) { throw std::bad_alloc(); });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(e.subject(), kPath);
  EXPECT_NE(std::string(e.what()).find("bad_alloc"), std::string::npos) << e.what();
}

TEST(IsolatedCall, AChildThatAbortsIsAnInputErrorNamingTheFile) {
  const Error e = isolatedError([](PipeWriter&) { std::abort(); });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(e.subject(), kPath);
  EXPECT_NE(std::string(e.what()).find("the reader crashed (signal 6"), std::string::npos)
      << e.what();
  expectNoChildLeft();
}

// A parent's crash handler (a crash reporter, a fuzzer saving its input) is the parent's.
char gHandlerMark[4096];
extern "C" void markCrash(int) {
  const int fd = ::open(gHandlerMark, O_CREAT | O_WRONLY, 0644);
  if (fd >= 0) ::close(fd);
  ::_exit(99);
}

TEST(IsolatedCall, TheParentsCrashHandlerDoesNotRunForTheChild) {
  const std::string mark = (test::scratchDir() / "handler-ran").string();
  ASSERT_LT(mark.size(), sizeof gHandlerMark);
  std::strcpy(gHandlerMark, mark.c_str());
  const auto previous = std::signal(SIGABRT, markCrash);
  const Error e = isolatedError([](PipeWriter&) { std::abort(); });
  std::signal(SIGABRT, previous);
  EXPECT_NE(std::string(e.what()).find("crashed (signal 6"), std::string::npos) << e.what();
  EXPECT_FALSE(std::filesystem::exists(mark));
}

TEST(IsolatedCall, AnyHandlerOfTheParentsIsDroppedInTheChild) {
  std::strcpy(gHandlerMark, (test::scratchDir() / "usr1-handler-ran").c_str());
  const auto previous = std::signal(SIGUSR1, markCrash);
  const Error e = isolatedError([](PipeWriter&) { ::raise(SIGUSR1); });
  std::signal(SIGUSR1, previous);
  EXPECT_NE(std::string(e.what()).find("crashed (signal 10"), std::string::npos) << e.what();
  EXPECT_FALSE(std::filesystem::exists(gHandlerMark));
}

TEST(IsolatedCall, AThrowOfSomethingElseEndsOnlyTheChild) {
  // Were it to escape, the child would go on with the caller's work (here, the rest of
  // the test run) and exit with the runner's status.
  const Error e = isolatedError([](PipeWriter&) { throw 42; });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_NE(std::string(e.what()).find("failed (exit status 3)"), std::string::npos) << e.what();
  expectNoChildLeft();
}

TEST(IsolatedCall, AHostThatIgnoresSigchldStillGetsAWholeResult) {
  // The kernel then reaps the child itself, and there is no status to wait for.
  const auto previous = std::signal(SIGCHLD, SIG_IGN);
  int received = 0;
  callIsolated(
      kPath, "the reader", [](PipeWriter& out) { out.value(5); },
      [&](PipeReader& in) { received = in.value<int>(); });
  const Error e = isolatedError([](PipeWriter&) { std::abort(); });
  std::signal(SIGCHLD, previous);
  EXPECT_EQ(received, 5);
  // Cut short with no status to say how: the system's failure, not the file's.
  EXPECT_EQ(e.kind(), ErrorKind::Runtime) << e.what();
  EXPECT_NE(std::string(e.what()).find("could not be waited for"), std::string::npos) << e.what();
}

TEST(IsolatedCall, AChildThatExitsWithoutAResultIsAnInputError) {
  // As a sanitizer ends a process where it finds a fault.
  const Error e = isolatedError([](PipeWriter&) { ::_exit(1); });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_NE(std::string(e.what()).find("the reader failed (exit status 1)"), std::string::npos)
      << e.what();
  expectNoChildLeft();
}

TEST(IsolatedCall, AResultCutShortIsTheChildsDeath) {
  const Error e = isolatedError(
      [](PipeWriter& out) {
        out.vector(std::vector<char>(1 << 20, 'x'));
        out.flush();
        ::raise(SIGKILL);
      },
      [](PipeReader& in) {
        std::vector<char> chunk;
        in.vector(chunk);
        in.value<int>();  // never sent
      });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_NE(std::string(e.what()).find("crashed (signal 9"), std::string::npos) << e.what();
  expectNoChildLeft();
}

TEST(IsolatedCall, AWholeResultFollowedByACrashIsNotTrusted) {
  bool consumed = false;
  const Error e = isolatedError(
      [](PipeWriter& out) {
        out.value(7);
        out.flush();
        std::abort();  // as assimp's heap overflows show only in its destructor
      },
      [&](PipeReader& in) { consumed = in.value<int>() == 7; });
  EXPECT_TRUE(consumed);
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_NE(std::string(e.what()).find("crashed (signal 6"), std::string::npos) << e.what();
}

TEST(IsolatedCall, AResultReadShortIsARuntimeError) {
  const Error e = isolatedError(
      [](PipeWriter& out) {
        out.value(1.0);
        out.value(2.0);
      },
      [](PipeReader& in) { in.value<double>(); });
  EXPECT_EQ(e.kind(), ErrorKind::Runtime);
  EXPECT_NE(std::string(e.what()).find("wrong length"), std::string::npos) << e.what();
  expectNoChildLeft();
}

TEST(IsolatedCall, AResultReadShortPastThePipeBufferIsARuntimeError) {
  // The child, still writing, fails on the closed pipe: the parent's misreading is not
  // the file's error.
  const Error e = isolatedError(
      [](PipeWriter& out) {
        out.vector(std::vector<char>(1 << 20, 'x'));
        out.vector(std::vector<char>(1 << 20, 'y'));
      },
      [](PipeReader& in) {
        std::vector<char> first;
        in.vector(first);
      });
  EXPECT_EQ(e.kind(), ErrorKind::Runtime) << e.what();
  EXPECT_NE(std::string(e.what()).find("wrong length"), std::string::npos) << e.what();
  expectNoChildLeft();
}

TEST(IsolatedCall, TheParentsOwnErrorPropagatesAndTheChildIsReaped) {
  // consume gives up early while the child still has megabytes to write.
  const Error e = isolatedError(
      [](PipeWriter& out) { out.vector(std::vector<char>(8 << 20, 'x')); },
      [](PipeReader&) { throw Error(ErrorKind::Input, kPath, "not what I expected"); });
  EXPECT_STREQ(e.what(), "not what I expected");
  expectNoChildLeft();
}

}  // namespace
}  // namespace envlight::detail
