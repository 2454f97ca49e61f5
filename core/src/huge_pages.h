// Large buffers on transparent huge pages where the kernel offers them on request
// (/sys/kernel/mm/transparent_hugepage/enabled = madvise). A first touch of fresh memory
// costs a page fault per 4 KiB page, which on a virtual machine can exceed the decode
// itself: a 2048x1024 RGB float map is 6144 faults, 70-80 ms on the machine of
// docs/design.md, "Image I/O and start-up". Internal to core.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace envlight::detail {

// Reserves room for `count` pixels in an empty buffer and advises huge pages for the whole
// 2 MiB pages inside it before anything touches it: fill it afterwards (resize, assign).
// A no-op for small buffers, and wherever the kernel declines.
void reserveOnHugePages(std::vector<glm::vec3>& pixels, std::size_t count);

}  // namespace envlight::detail
