// The reference irradiance a bake's accuracy report is measured against: the exact
// integral E(n) = integral of L(w) max(0, n . w) dw of the piecewise-constant lat-long
// map, fast.
//
// Why it can be fast and still exact: on texels entirely above a receiver's horizon the
// integrand is linear in w, so a block of such texels contributes n . S_b with
// S_b = sum over its texels of L_t V_t (V_t the texel's closed-form direction integral,
// accuracy.cpp). A pyramid of blocks (2 x 2 texels or more, up to a few blocks across the
// map) stores S_b, its luminous flux and a bounding cone; each normal walks it, taking
// whole blocks above the horizon as one dot product, dropping those below, and opening
// those the horizon crosses while their flux times the cosine's range over them could move
// E by more than a budget (kStraddleBudget of the map's flux over its width per texel of
// the block's side, summed over the ~2 W horizon texels). Below it a block or texel keeps
// max(0, n . S), which errs by at most that bound and only low; texels still over it are
// split (2 x 2, recursively). At most O(W) blocks per normal instead of O(W H) texels, and
// about constant for smooth maps. So the result matches bruteForceIrradiance (which
// splits every horizon texel 16 x 16) to within 1e-5 of the mean irradiance on the
// bundled maps, at a cost of a few hundred milliseconds per thousand normals for a
// 2048 x 1024 map (tests/sh/reference_test.cpp holds it to the brute force on the bundled
// maps, a 2048 x 1024 one and a sun).
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/core/image.h"

namespace envlight::sh {

enum class ReferenceKind {
  Fast,        // hierarchicalIrradiance (the default)
  BruteForce,  // bruteForceIrradiance (accuracy.h), O(W H) per normal
};

// "fast" | "brute"; Error(Usage, "--reference") otherwise.
ReferenceKind parseReferenceKind(std::string_view name);
std::string_view referenceKindName(ReferenceKind kind);

// Called with (normals done, normals in all) between batches, on the calling thread.
using ReferenceProgress = std::function<void(std::size_t, std::size_t)>;

// E(n) at each unit normal, as above. The map must be non-empty, finite and non-negative
// (sanitiseEnvironment); normals in parallel (oneTBB). Normals laid out as
// antipodalFibonacciSphere lays them (the second half the first half's negations) cost
// half: E(-n) = E(n) - n . S, S the map's first moment.
std::vector<glm::dvec3> hierarchicalIrradiance(const ImageRGB& map,
                                               const std::vector<glm::dvec3>& normals,
                                               const ReferenceProgress& progress = {});

// The reference of `kind`.
std::vector<glm::dvec3> referenceIrradiance(ReferenceKind kind, const ImageRGB& map,
                                            const std::vector<glm::dvec3>& normals,
                                            const ReferenceProgress& progress = {});

}  // namespace envlight::sh
