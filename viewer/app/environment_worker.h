// The lighting half of the viewer's rebuilds, off the UI thread: reading a map, its
// accuracy reference and its model (environment_model.h's buildEnvironment, the bake's
// automatic choice) take seconds on large maps (the bake's choice alone, 3.1-3.4 s on an
// 8192x4096 map: docs/results.md), and the window keeps drawing the last lighting meanwhile.
// One job runs at a time; a newer request replaces a waiting one, and a running job's
// result is dropped once a newer request exists.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "environment_model.h"

namespace envlight::view {

struct EnvironmentRequest {
  EnvironmentSettings settings;
  // A map already read (the settings changed, not the path): reused with its reference.
  // Null: read settings.path.
  std::shared_ptr<const ImageRGB> map;
  std::shared_ptr<const AccuracyReference> reference;
};

struct BuiltEnvironment {
  EnvironmentSettings settings;  // as requested
  std::shared_ptr<const ImageRGB> map;
  std::shared_ptr<const AccuracyReference> reference;
  bool newMap = false;             // read for this request
  std::vector<std::string> notes;  // the reader's, for the user
  EnvironmentModel model;
};

class EnvironmentWorker {
 public:
  EnvironmentWorker();
  ~EnvironmentWorker();  // the running job finishes; nothing more starts
  EnvironmentWorker(const EnvironmentWorker&) = delete;
  EnvironmentWorker& operator=(const EnvironmentWorker&) = delete;

  void request(EnvironmentRequest request);
  // The newest finished build not taken yet, if it is the newest request's; rethrows that
  // request's error (a map that cannot be read) once.
  std::optional<BuiltEnvironment> take();
  bool busy() const;  // a request waits or runs, or its build or error is not taken yet
  void wait();        // until no request waits or runs
  void cancel();      // drops the waiting request and the running one's result
  // The settings of the newest request, if any.
  std::optional<EnvironmentSettings> requested() const;

 private:
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<EnvironmentRequest> queued_;
  std::optional<EnvironmentSettings> requested_;
  std::uint64_t newest_ = 0;  // the newest request's number
  bool running_ = false, stop_ = false;
  std::optional<BuiltEnvironment> finished_;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the rest is constructed
};

}  // namespace envlight::view
