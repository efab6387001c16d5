#include "visaccess/core/process_memory.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

namespace visaccess {

void prefer_huge_pages_for_the_heap() {
    if (const char* tunables = std::getenv("GLIBC_TUNABLES"); tunables && std::strstr(tunables, "glibc.malloc")) return;
    constexpr std::size_t huge_page = std::size_t{2} << 20, reserve = std::size_t{128} << 20;
    // Blocks up to 32 MiB (glibc's most) from the heap rather than a mapping each, and the
    // heap never given back below 512 MiB: only the part marked below is on huge pages.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    // The heap's free top given back, then one growth by `reserve` (address space only:
    // nothing is touched) and the new free top marked. Growth beyond it is in small pages.
    // The probe is larger than all free memory, so no free block can hold it: the heap grows.
    malloc_trim(0);
    mallopt(M_TOP_PAD, static_cast<int>(reserve));
    const std::size_t probe_size = std::min<std::size_t>(mallinfo2().fordblks + huge_page, (32u << 20) - 4096);
    void* probe = std::malloc(probe_size);
    mallopt(M_TOP_PAD, 128 << 10);  // glibc's default again
    if (!probe) return;
    const auto from = (reinterpret_cast<std::uintptr_t>(probe) + huge_page - 1) & ~(huge_page - 1);
    std::free(probe);
    const auto to = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(huge_page - 1);
    if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
}

}  // namespace visaccess
