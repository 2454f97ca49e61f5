// Large buffers on transparent huge pages where the kernel offers them on request
// (/sys/kernel/mm/transparent_hugepage/enabled = madvise). A first touch of fresh memory
// costs a page fault per 4 KiB page, which on a virtual machine can exceed the work on it:
// a 2048x1024 RGB float map is 6144 faults, 70-80 ms on the machine of docs/design.md,
// "Image I/O and start-up".
#pragma once

#include <cstddef>
#include <vector>

namespace envlight {

// Advises huge pages for the whole 2 MiB pages inside [data, data + bytes). Advice only: a
// no-op for small buffers, and wherever the kernel declines.
void adviseHugePages(void* data, std::size_t bytes);

// Reserves room for `count` elements in an empty buffer and advises huge pages for it
// before anything touches it: fill it afterwards (resize, assign).
template <class T>
void reserveOnHugePages(std::vector<T>& buffer, std::size_t count) {
  buffer.reserve(count);  // allocated, not yet touched
  adviseHugePages(buffer.data(), count * sizeof(T));
}

}  // namespace envlight
