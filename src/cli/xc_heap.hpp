#pragma once
/** The heap of an XC scoring process on transparent huge pages (xc_heap.cpp says why). */

namespace optiline::cli {

/** Keeps large allocations on the main heap, keeps freed memory for reuse, and asks the kernel
 *  for transparent huge pages on a reserved stretch of it; does nothing where the C library or
 *  the kernel offers none of this. Call once, before the scoring allocates. `populate`: fault the
 *  first 8 MiB in now, for a process that scores one flight itself (not for one that forks
 *  workers: their first write to a huge page the parent touched would copy it 4 KiB at a time). */
void use_huge_page_heap(bool populate) noexcept;

}  // namespace optiline::cli
