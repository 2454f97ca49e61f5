// The geometry half of the viewer's relighting, off the UI thread: disks, tree, the
// n-direction occlusion and the per-light cone queries of one pose (shadeMesh with no
// lighting, then queryLightVisibility), which is all that a lighting change keeps
// (paper, sec. 3). The window keeps drawing with the last published result while a job
// runs. A job is progressive: a coarse cut (a larger lod) is published first, then the
// cut asked for. A newer request supersedes the running one: it stops after the stage it
// is in (the traversal has no cancellation point inside), and a result older than one
// already published is never published.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <tbb/task_arena.h>

#include "envlight/occlusion/mesh_shading.h"

namespace envlight::view {

struct VisibilityRequest {
  std::uint64_t key = 0;  // what the caller calls this geometry (a generation count)
  std::shared_ptr<const Mesh> mesh;
  std::vector<glm::vec3> pose;
  MeshShadingOptions options;     // options.occlusion.lod: the cut asked for
  std::vector<sh::Light> lights;  // queried with the occlusion, so a swap needs no query
  float coarseLod = 0.0f;         // > options.occlusion.lod: that cut is published first
};

// One published stage: shadeMesh's result without radiance (r.lightVisibility holds a row
// per light of `lights`).
struct KeptVisibility {
  std::uint64_t key = 0;
  std::uint64_t sequence = 0;  // the request's number: later requests have larger ones
  bool final = false;          // the cut asked for (not the coarse one)
  std::shared_ptr<const Mesh> mesh;
  MeshShadingOptions options;  // what this stage ran with (its lod, for the light queries)
  std::vector<sh::Light> lights;
  MeshShadingResult result;
  double milliseconds = 0.0;  // the stage's wall time
};

// The coarse cut for `lod`: twice as loose, at least 0.75 (a fraction of the cost on the
// bundled meshes); 0 when `lod` is already that coarse (no coarse stage).
float coarseLodFor(float lod);

// The background threads' share: a nicer OS priority for the calling thread (Linux nice
// is per thread), and the cores a background arena may use (all but one).
void lowerThisThreadsPriority();
int backgroundConcurrency();
// Both, for a background thread (the visibility and environment workers, the relighter's
// cone queries): its priority lowered, and a low-priority arena one core short, so the
// UI thread's parallel shading is never stuck behind the background's tasks.
tbb::task_arena enterBackground();

class VisibilityWorker {
 public:
  VisibilityWorker();
  ~VisibilityWorker();  // stops after the running stage and joins
  VisibilityWorker(const VisibilityWorker&) = delete;
  VisibilityWorker& operator=(const VisibilityWorker&) = delete;

  // Queues `request` in place of any queued one and supersedes the running one, unless
  // the latest request already had this key (then nothing happens).
  void request(VisibilityRequest request);
  // The same job on the calling thread, final cut only (the GPU occlusion pass needs the
  // caller's GL context); it supersedes whatever runs in the background.
  void runHere(VisibilityRequest request);

  // The newest published stage (null before the first). Rethrows, once, the error of a
  // job that failed (a bad option found by the traversal).
  std::shared_ptr<const KeptVisibility> latest();
  bool busy() const;                               // a job queued or running
  void wait();                                     // until no job is queued or running
  std::optional<std::uint64_t> latestKey() const;  // the key of the last request

  // Occlusion traversals started (each stage of a job counts one), and light queries.
  std::uint64_t occlusionRuns() const { return occlusionRuns_.load(); }
  std::uint64_t lightQueries() const { return lightQueries_.load(); }

 private:
  struct Job {
    VisibilityRequest request;
    std::uint64_t sequence = 0;
  };
  void loop();
  // Runs `job`'s stages, publishing each; stops early when `superseded` says so.
  void execute(const Job& job, bool coarseFirst);
  bool superseded(std::uint64_t sequence) const { return newestSequence_.load() != sequence; }
  void publish(std::shared_ptr<KeptVisibility> kept);

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<Job> queued_;
  bool running_ = false, stop_ = false;
  std::uint64_t nextSequence_ = 1;
  std::optional<std::uint64_t> latestKey_;
  std::atomic<std::uint64_t> newestSequence_{0};
  std::shared_ptr<const KeptVisibility> published_;
  std::exception_ptr error_;
  std::atomic<std::uint64_t> occlusionRuns_{0}, lightQueries_{0};
  std::thread thread_;
};

}  // namespace envlight::view
