#include "nami/core/MemoryPolicy.hpp"

#include <cstdlib> // (defines __GLIBC__ where it is glibc)
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace nami {

void useSystemMemoryForLargeArrays() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 64 * 1024);
#endif
}

void releaseFreeMemory() {
#if defined(__GLIBC__)
    malloc_trim(0); // free pages inside the heap too, not only at its top
#endif
}

} // namespace nami
