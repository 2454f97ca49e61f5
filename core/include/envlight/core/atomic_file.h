// A file written under a temporary name and renamed into place on commit(), so readers
// never see a partial file. If commit() is never reached (an exception, an early
// return) the destructor removes the temporary.
#pragma once

#include <string>

namespace envlight {

class AtomicFile {
 public:
  // Throws Error(Runtime) naming `target` when it is a folder, or its folder does not
  // exist or is not writable.
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The temporary path to write to; it keeps the target's extension so format
  // detection by name (OpenEXR or OIIO, image_io.h) still works.
  const std::string& tempPath() const { return temp_; }
  const std::string& target() const { return target_; }

  // Renames the temporary onto the target. Throws Error(Runtime) on failure.
  void commit();

 private:
  std::string target_;
  std::string temp_;
  bool committed_ = false;
  int slot_ = -1;  // in the table removeTemporaryFilesForSignal sweeps
};

// Writes `contents` to `path` atomically.
void writeTextFileAtomically(const std::string& path, const std::string& contents);

// A finished output that belongs to a set (a bake's folder of maps and sh.json): while
// alive and not released, removeTemporaryFilesForSignal removes it too, so an interrupt
// between the first and the last file of the set leaves none of them. Register each path
// before writing it; a folder is removed (if empty) after the files.
class RemovedOnSignal {
 public:
  enum class Kind { File, Folder };
  explicit RemovedOnSignal(const std::string& path, Kind kind = Kind::File);
  ~RemovedOnSignal();
  RemovedOnSignal(const RemovedOnSignal&) = delete;
  RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;
  void release();  // the set is complete: keep it

 private:
  int slot_ = -1;
};

// Removes every temporary file of AtomicFiles still alive, and the paths of live
// RemovedOnSignal guards. Async-signal-safe (unlink
// over a fixed table), so an application's SIGINT/SIGTERM handler can call it before it
// exits: an interrupted run leaves no temporary behind (the targets were never touched).
void removeTemporaryFilesForSignal() noexcept;

}  // namespace envlight
