// The XC scorer's memory on transparent huge pages.
//
// Why: a process scoring one flight touches about 11 MB of fresh heap for a 2.4 MB IGC file (the
// text, the parsed fixes, the scored positions, their 3-D points, the box tree, the per-fix
// furthest bounds), and on the virtual machines this project is measured on a first touch of a
// 4 KiB page costs 8-13 us (measured: 16 MiB touched page by page 55 ms, with MAP_POPULATE 33
// ms, on huge pages 0.9 ms). That was most of the scoring process's time on the median flight:
// dup-fixes --best-only, 4 860 page faults, 65 ms in process under load; with the heap on huge
// pages 2 700 faults (the rest is the dynamic loader's) and 36 ms, furthest bounds 15.8 -> 2.3
// ms, reading the file 12.8 -> 1.6 ms (README, "Speed and memory"). glibc's own
// `glibc.malloc.hugetlb=1` tunable does this but is read from the environment at start-up only.
//
// How: (1) allocations up to 32 MiB (glibc's largest mmap threshold) come from the main heap
// instead of each from its own fresh mapping, and freed memory is kept (no trim), so a later
// allocation reuses pages already touched; (2) the heap is grown once by kReserveBytes, and that
// stretch is marked MADV_HUGEPAGE, so the kernel backs it with 2 MiB pages as they are first
// touched. The reserve is address space, not memory: only touched huge pages are resident.
// Forked batch workers inherit the marked heap. Allocations past the reserve or above 32 MiB get
// ordinary pages, as before; nothing else changes.
#include "cli/xc_heap.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace optiline::cli {

void use_huge_page_heap(bool populate) noexcept {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  static bool done = false;
  if (done) return;
  done = true;
  constexpr int kMmapThreshold = 32 << 20;           // glibc's largest (HEAP_MAX / 2 on LP64)
  constexpr int kTrimThreshold = 1 << 30;            // never give memory back mid-run
  constexpr std::size_t kReserveBytes = 512u << 20;  // the largest flights need ~60 MB
  constexpr std::uintptr_t kHuge = 2u << 20;
  if (mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 0) return;
  mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
  mallopt(M_TOP_PAD, static_cast<int>(kReserveBytes));
  // One allocation larger than what the heap's top has free makes malloc grow the heap by it plus
  // the pad; freed, it stays (no trim), so the whole stretch is the heap's from here on.
  void* probe = std::malloc(4 << 20);
  if (probe == nullptr) return;
  const auto lo = (reinterpret_cast<std::uintptr_t>(probe) + kHuge - 1) & ~(kHuge - 1);
  std::free(probe);
  const auto hi = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHuge - 1);
  mallopt(M_TOP_PAD, 128 << 10);  // later growth (past the reserve) by glibc's default pad
  // Only the stretch just grown: where malloc is not glibc's heap (a sanitizer's allocator),
  // the probe lies elsewhere and nothing is marked.
  if (hi > lo && hi - lo <= kReserveBytes + (8u << 20)) {
    madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#ifdef MADV_POPULATE_WRITE
    // Left to first touch, some of the marked stretch still faulted in 4 KiB pages: on the
    // median flight (flat-xcontest-100.59) a whole 2 MiB past lo, 512 faults, on most runs
    // (`perf record -e page-faults -d`; a huge page first read maps the shared zero page, and
    // the write after it is served in small pages). Faulting the first kPopulateBytes in for
    // writing makes them huge pages at once: 960 -> 527 faults, task clock 27.8 -> 26.0 ms (mean
    // of 12 runs each). Every flight uses that much; clearing 2 MiB takes about 0.1 ms.
    constexpr std::size_t kPopulateBytes = 8u << 20;
    if (populate) {
      madvise(reinterpret_cast<void*>(lo), std::min<std::size_t>(kPopulateBytes, hi - lo),
              MADV_POPULATE_WRITE);
    }
#endif
  }
#endif
}

}  // namespace optiline::cli
