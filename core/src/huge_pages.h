// Large buffers on transparent huge pages where the kernel offers them on request
// (/sys/kernel/mm/transparent_hugepage/enabled = madvise). A first touch of fresh memory
// costs a page fault per 4 KiB page, which on a virtual machine can exceed the decode
// itself: a 2048x1024 RGB float map is 6144 faults, 70-80 ms on the machine of
// docs/design.md, "Image I/O and start-up". Internal to core.
#pragma once

#include <cstddef>

namespace envlight::detail {

// Advises huge pages for the whole 2 MiB pages inside [data, data + bytes) that nothing
// has touched yet; a no-op for small buffers, and wherever the kernel declines.
void adviseHugePages(void* data, std::size_t bytes);

}  // namespace envlight::detail
