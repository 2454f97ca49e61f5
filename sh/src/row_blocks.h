// A deterministic parallel sum over rows: each block of kRowsPerBlock rows sums into its own
// slot, and the slots are added in order, whatever the threads do, so that a projection
// is the same bits on any thread count. The bake's auto choice compares errors with the
// tolerance, and a last-bit difference in the coefficients (tbb::parallel_reduce's split
// follows the threads) flipped a map made to ring between order 1 and 4 from run to run.
// tbb::parallel_deterministic_reduce gives the same guarantee but made the lat-long
// projection 8 % slower (BM_ProjectLatLong/2048/8: 15.8-16.1 ms against 14.7-14.8).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace envlight::sh::detail {

inline constexpr int kRowsPerBlock = 4;

// The sum over rows [rowBegin, rowEnd) of `count` coefficients: `addRows(first, end, acc)`
// adds rows [first, end) into acc (count entries, zero to begin with).
template <typename AddRows>
std::vector<glm::dvec3> sumRowBlocks(int rowBegin, int rowEnd, int count, const AddRows& addRows) {
  using Acc = std::vector<glm::dvec3>;
  const int blocks = std::max(0, (rowEnd - rowBegin + kRowsPerBlock - 1) / kRowsPerBlock);
  std::vector<Acc> partial(std::size_t(blocks), Acc(std::size_t(count), glm::dvec3(0.0)));
  tbb::parallel_for(tbb::blocked_range<int>(0, blocks), [&](const tbb::blocked_range<int>& r) {
    for (int b = r.begin(); b < r.end(); ++b) {
      const int first = rowBegin + b * kRowsPerBlock;
      addRows(first, std::min(rowEnd, first + kRowsPerBlock), partial[std::size_t(b)]);
    }
  });
  Acc total(std::size_t(count), glm::dvec3(0.0));
  for (const Acc& p : partial)
    for (std::size_t k = 0; k < total.size(); ++k) total[k] += p[k];
  return total;
}

}  // namespace envlight::sh::detail
