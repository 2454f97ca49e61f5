#include "envlight/core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "envlight/core/error.h"

namespace envlight {
namespace fs = std::filesystem;

namespace {
std::atomic<int> g_counter{0};

// The temporaries of live AtomicFiles, for removeTemporaryFilesForSignal. A fixed table
// of fixed buffers: a signal handler may not allocate or take locks. Slots are claimed
// and released with atomics; 64 concurrent outputs is far more than any command writes.
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
bool g_isFolder[kSlots];
std::atomic<bool> g_used[kSlots];

int claimSlot(const std::string& path, bool folder = false) {
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_used[i].compare_exchange_strong(expected, true)) {
      std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
      g_isFolder[i] = folder;
      return i;
    }
  }
  return -1;
}

void releaseSlot(int slot) {
  if (slot >= 0) g_used[slot].store(false);
}
}  // namespace

void removeTemporaryFilesForSignal() noexcept {
  // Files first, then the folders they emptied (rmdir only removes an empty folder).
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i].load() && !g_isFolder[i]) ::unlink(g_paths[i]);
  }
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i].load() && g_isFolder[i]) ::rmdir(g_paths[i]);
  }
}

RemovedOnSignal::RemovedOnSignal(const std::string& path, Kind kind)
    : slot_(claimSlot(path, kind == Kind::Folder)) {}

RemovedOnSignal::~RemovedOnSignal() {
  releaseSlot(slot_);
}

void RemovedOnSignal::release() {
  releaseSlot(slot_);
  slot_ = -1;
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  const fs::path t(target_);
  fs::path dir = t.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (fs::is_directory(t, ec))
    throwRuntimeError(target_, "is a folder; give the name of a file to write");
  if (!fs::is_directory(dir, ec)) {
    throwRuntimeError(target_, "output folder '" + dir.string() + "' does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throwRuntimeError(target_, "output folder '" + dir.string() + "' is not writable");
  }
  // Hidden, unique per process and object; same folder so rename() is atomic.
  std::string name = ".";
  name += t.stem().string();
  name += ".envlight-tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(g_counter++);
  name += t.extension().string();
  temp_ = (dir / name).string();
  slot_ = claimSlot(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  releaseSlot(slot_);
}

void AtomicFile::commit() {
  // POSIX rename and its errno: std::filesystem::rename's error_code read "Success" for a
  // target that had become a folder.
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::error_code ec;
    fs::remove(temp_, ec);
    throwRuntimeError(target_, "cannot write: " + why);
  }
  committed_ = true;
}

void writeTextFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    out << contents;
    out.flush();
    if (!out) throwRuntimeError(path, "cannot write");
  }
  file.commit();
}

}  // namespace envlight
