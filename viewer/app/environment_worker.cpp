#include "environment_worker.h"

#include <tbb/task_arena.h>

#include <utility>

#include "scene_source.h"
#include "visibility_worker.h"  // enterBackground

namespace envlight::view {

EnvironmentWorker::EnvironmentWorker() : thread_([this] { loop(); }) {}

EnvironmentWorker::~EnvironmentWorker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    queued_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void EnvironmentWorker::request(EnvironmentRequest request) {
  {
    const std::lock_guard lock(mutex_);
    requested_ = request.settings;
    ++newest_;
    queued_ = std::move(request);
    finished_.reset();
    error_ = nullptr;
  }
  wake_.notify_all();
}

std::optional<BuiltEnvironment> EnvironmentWorker::take() {
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return std::exchange(finished_, std::nullopt);
}

bool EnvironmentWorker::busy() const {
  const std::lock_guard lock(mutex_);
  return running_ || queued_.has_value() || finished_.has_value() || error_ != nullptr;
}

void EnvironmentWorker::cancel() {
  const std::lock_guard lock(mutex_);
  queued_.reset();
  requested_.reset();
  ++newest_;  // the running job's result is dropped
  finished_.reset();
  error_ = nullptr;
  if (!running_) idle_.notify_all();
}

void EnvironmentWorker::wait() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !running_ && !queued_; });
}

std::optional<EnvironmentSettings> EnvironmentWorker::requested() const {
  const std::lock_guard lock(mutex_);
  return requested_;
}

void EnvironmentWorker::loop() {
  tbb::task_arena arena = enterBackground();
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || queued_; });
    if (stop_) return;
    EnvironmentRequest job = std::move(*queued_);
    queued_.reset();
    const std::uint64_t number = newest_;
    running_ = true;
    lock.unlock();
    std::optional<BuiltEnvironment> built;
    std::exception_ptr error;
    try {
      arena.execute([&] {
        BuiltEnvironment b;
        b.settings = job.settings;
        b.newMap = !job.map;
        if (b.newMap) {
          b.map = std::make_shared<const ImageRGB>(loadEnvironment(job.settings.path, b.notes));
          b.reference = std::make_shared<const AccuracyReference>(
              computeAccuracyReference(*b.map, job.settings.path));
        } else {
          b.map = std::move(job.map);
          b.reference = std::move(job.reference);
        }
        b.model = buildEnvironment(*b.map, job.settings, *b.reference);
        built = std::move(b);
      });
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    running_ = false;
    if (number == newest_) {  // else superseded: dropped
      finished_ = std::move(built);
      error_ = error;
    }
    if (!queued_) idle_.notify_all();
  }
}

}  // namespace envlight::view
