#pragma once
// The visaccess process's heap, set up for a short life that touches tens of megabytes.

namespace visaccess {

// Puts the heap on transparent huge pages, where the kernel offers them on request
// (/sys/kernel/mm/transparent_hugepage/enabled "madvise" or "always"), and keeps blocks of
// up to 32 MiB on it. A process that opens libOSMesa touches about 40 MB of fresh heap
// (LLVM's start-up, the GL context, framebuffers that llvmpipe zeroes), and on these
// virtual machines each 4 KiB page's first touch is a fault of several microseconds:
// 2 MiB pages take the whole process from about 185 to 145 ms (bench/speed_process).
// Left alone when GLIBC_TUNABLES already sets a malloc tunable (the user's choice) and
// where the kernel has no huge pages (madvise fails, harmlessly). Call it first in main().
void prefer_huge_pages_for_the_heap();

}  // namespace visaccess
