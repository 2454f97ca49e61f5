// Auto quality: "model no more than a scene needs". Given a tolerance, the cheapest
// configuration that meets it, measured on the scene at hand (the lighting's, the SH order,
// lights and window, is sh::chooseQuality, sh/quality.h):
//  - occlusion: the LOD threshold and direction count whose AO, on a fixed subsample of
//    receivers, is within the tolerance (mean absolute error) of a reference: the lod-0
//    tree (every disk) at 64 directions, i.e. what the method converges to; the
//    candidates' cost is their measured time on that subsample.
// Both report what they chose, the errors measured, and whether the tolerance was met (if
// nothing meets it, the most accurate candidate is kept and `met` is false).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "envlight/core/image.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/occlusion/mesh_shading.h"

namespace envlight {

// ---- occlusion -------------------------------------------------------------------------

struct OcclusionQualityOptions {
  std::vector<float> lods = {1.0f, 0.5f, 0.35f, 0.25f, 0.15f, 0.1f};
  std::vector<int> directions = {4, 9, 16, 25, 36};
  std::size_t receivers = 256;  // subsample size (every disk when the mesh has fewer)
  std::uint32_t seed = 1;       // of the subsample
  std::string tree = "auto";
  CombineMode combine = OcclusionOptions{}.combine;
  // The candidates and their reference (lod 0, 64 cells) are measured without the exact
  // near field: the subsample's receivers are a prefix of permuted disks, and the near
  // field changes only the nearest leaves, which every lod opens alike.
};

struct OcclusionCandidate {
  float lod = 0.0f;
  int directions = 0;
  double meanError = 0.0, p95Error = 0.0;  // AO vs the reference, on the subsample
  double ms = 0.0;                         // the subsample's time (min of 3)
};

struct OcclusionQualityChoice {
  float lod = 0.25f;
  int directions = 16;
  double meanError = 0.0, p95Error = 0.0;  // of the choice, as above
  double ms = 0.0;                         // subsample time of the choice
  double estimatedFrameMs = 0.0;           // ms scaled to every receiver
  bool met = false;
  std::size_t receivers = 0;                   // subsample size used
  std::vector<OcclusionCandidate> candidates;  // everything measured, in search order
};

// `positions` is the pose (the rest positions or a keyframe) of `mesh`. Throws
// Error(Usage, "--quality") for a tolerance outside (0, 1), and what shadeMesh throws.
OcclusionQualityChoice chooseOcclusionQuality(const Mesh& mesh,
                                              const std::vector<glm::vec3>& positions,
                                              double tolerance,
                                              const OcclusionQualityOptions& options = {});

// ---- tree update frequency (animated meshes) --------------------------------------------

struct UpdateIntervalChoice {
  bool animated = false;    // false: a static mesh, shaded once (every = 1)
  int every = 1;            // re-shade every k-th frame (1, 2, 4 or 8), reusing it in between
  double staleError = 0.0;  // of the choice: mean |AO(f + k - 1) - AO(f)|, worst of 4 start frames
  struct Candidate {
    int every = 1;
    double staleError = 0.0;
  };
  std::vector<Candidate> candidates;  // measured, in order (stops at the first over the tolerance)
};

// The longest interval k in {1, 2, 4, 8} (at most the clip's frames) over which the
// occlusion of `mesh` with `quality`'s lod and directions changes by no more than
// `tolerance` (mean absolute AO on the same receiver subsample), so the disks, tree and
// occlusion need updating only every k frames. Throws as chooseOcclusionQuality.
UpdateIntervalChoice chooseUpdateInterval(const Mesh& mesh, double tolerance,
                                          const OcclusionQualityChoice& quality,
                                          const OcclusionQualityOptions& options = {});
std::string describe(const UpdateIntervalChoice& choice);

// Writes the choice into shading options (lod, directions).
void applyQuality(const OcclusionQualityChoice& choice, MeshShadingOptions& options);

// One line for a report: "lod 0.35, 16 directions: AO error 0.004 mean (p95 0.012) ...".
std::string describe(const OcclusionQualityChoice& choice);

// "2%" or "0.02" -> 0.02; Error(Usage, `option`) for anything outside (0, 1).
double parseQualityTolerance(const std::string& text, const std::string& option = "--quality");

}  // namespace envlight
