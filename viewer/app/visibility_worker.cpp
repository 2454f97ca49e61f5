#include "visibility_worker.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <tbb/task_arena.h>

#include <cerrno>

#include <algorithm>
#include <chrono>
#include <utility>

namespace envlight::view {

float coarseLodFor(float lod) {
  const float coarse = std::max(2.0f * lod, 0.75f);
  return coarse > lod && lod < 0.75f ? coarse : 0.0f;
}

VisibilityWorker::VisibilityWorker() : thread_([this] { loop(); }) {}

VisibilityWorker::~VisibilityWorker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    queued_.reset();
    newestSequence_ = 0;  // the running job stops after its stage
  }
  wake_.notify_all();
  thread_.join();
}

void VisibilityWorker::request(VisibilityRequest request) {
  {
    const std::lock_guard lock(mutex_);
    if (latestKey_ == request.key) return;
    latestKey_ = request.key;
    const std::uint64_t sequence = nextSequence_++;
    newestSequence_ = sequence;
    queued_ = Job{std::move(request), sequence};
  }
  wake_.notify_all();
}

void VisibilityWorker::runHere(VisibilityRequest request) {
  std::uint64_t sequence = 0;
  {
    const std::lock_guard lock(mutex_);
    latestKey_ = request.key;
    sequence = nextSequence_++;
    newestSequence_ = sequence;
    queued_.reset();
  }
  execute(Job{std::move(request), sequence}, false);
}

void lowerThisThreadsPriority() {
  // Linux nice values are per thread: the window's thread wins a contended core. Best
  // effort (a failure leaves the thread as it is).
  errno = 0;
  const int nice = getpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)));
  if (errno == 0) setpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)), std::min(nice + 10, 19));
}

int backgroundConcurrency() {
  // One core is left to the window (a frame must not wait for the traversal).
  return std::max(1, int(std::thread::hardware_concurrency()) - 1);
}

tbb::task_arena enterBackground() {
  lowerThisThreadsPriority();
  return tbb::task_arena(backgroundConcurrency(), 1, tbb::task_arena::priority::low);
}

void VisibilityWorker::loop() {
  tbb::task_arena arena = enterBackground();
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || queued_; });
    if (stop_) return;
    const Job job = std::move(*queued_);
    queued_.reset();
    running_ = true;
    lock.unlock();
    try {
      arena.execute([&] { execute(job, true); });
    } catch (...) {
      const std::lock_guard errorLock(mutex_);
      if (!superseded(job.sequence)) error_ = std::current_exception();
    }
    lock.lock();
    running_ = false;
    if (!queued_) idle_.notify_all();
  }
}

void VisibilityWorker::execute(const Job& job, bool coarseFirst) {
  const VisibilityRequest& req = job.request;
  std::vector<float> cuts;
  if (coarseFirst && req.coarseLod > req.options.occlusion.lod) cuts.push_back(req.coarseLod);
  cuts.push_back(req.options.occlusion.lod);
  for (std::size_t stage = 0; stage < cuts.size(); ++stage) {
    if (superseded(job.sequence)) return;
    MeshShadingOptions options = req.options;
    options.occlusion.lod = cuts[stage];
    ++occlusionRuns_;
    const auto start = std::chrono::steady_clock::now();
    auto kept = std::make_shared<KeptVisibility>();
    kept->result = shadeMesh(*req.mesh, req.pose, nullptr, options);
    for (const sh::Light& l : req.lights) {
      ++lightQueries_;
      kept->result.lightVisibility.push_back(
          queryLightVisibility(kept->result, l, options.occlusion));
    }
    kept->key = req.key;
    kept->sequence = job.sequence;
    kept->final = stage + 1 == cuts.size();
    kept->mesh = req.mesh;
    kept->options = options;
    kept->milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    kept->lights = req.lights;
    publish(std::move(kept));
  }
}

void VisibilityWorker::publish(std::shared_ptr<KeptVisibility> kept) {
  const std::lock_guard lock(mutex_);
  // A stage of a superseded job still shows (the window draws the newest result it has),
  // unless something newer is already published.
  if (published_ && published_->sequence > kept->sequence) return;
  if (published_ && published_->sequence == kept->sequence && published_->final) return;
  published_ = std::move(kept);
}

std::shared_ptr<const KeptVisibility> VisibilityWorker::latest() {
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return published_;
}

bool VisibilityWorker::busy() const {
  const std::lock_guard lock(mutex_);
  return running_ || queued_;
}

void VisibilityWorker::wait() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !running_ && !queued_; });
}

std::optional<std::uint64_t> VisibilityWorker::latestKey() const {
  const std::lock_guard lock(mutex_);
  return latestKey_;
}

}  // namespace envlight::view
