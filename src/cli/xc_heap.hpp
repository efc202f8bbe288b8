#pragma once
/** The heap of an XC scoring process on transparent huge pages (xc_heap.cpp says why). */

namespace optiline::cli {

/** Keeps large allocations on the main heap, keeps freed memory for reuse, and asks the kernel
 *  for transparent huge pages on a reserved stretch of it; does nothing where the C library or
 *  the kernel offers none of this. Call once, before the scoring allocates. */
void use_huge_page_heap() noexcept;

}  // namespace optiline::cli
