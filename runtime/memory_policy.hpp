// How an fbchart process treats memory it frees.
#pragma once

namespace fbc {

// Keep freed memory in the allocator for reuse instead of handing it back to the system.
// Loading a chart frees its XML tree for the compiler to take, and a sweep compiles variant
// after variant; glibc would otherwise map each large array afresh and unmap it on free,
// and every new page costs a fault (3 ms per MiB on some virtual machines). Call once, first.
void keep_freed_memory();

}  // namespace fbc
