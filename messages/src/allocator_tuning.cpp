#include "hydrofrac/messages/allocator_tuning.hpp"

#include <malloc.h>

namespace hydrofrac::protocol {

void keep_large_buffers_in_heap() {
  // Blocks up to 256 MB come from the heap and are reused; the heap is trimmed only when more
  // than 512 MB sit free at its top.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace hydrofrac::protocol
