#include "runtime/memory_policy.hpp"

#include <malloc.h>

namespace fbc {

void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);  // arrays up to 256 MiB come from the heap, so they are reused
  mallopt(M_TRIM_THRESHOLD, 1 << 30);    // and the heap's free top is kept up to 1 GiB
}

}  // namespace fbc
