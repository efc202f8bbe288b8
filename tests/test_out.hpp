#pragma once
/** The output folder of the running test program: `<program>-out` beside it
 *  (OPTILINE_TEST_OUT expands to this call). It is found at run time, from /proc/self/exe, so that
 *  every test program compiles with the same definitions and can share one precompiled header. */
namespace optiline::test {
const char* test_out_dir();
}  // namespace optiline::test
