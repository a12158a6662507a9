#pragma once
// PDW_VECTOR_CLONES marks a pixel loop to be compiled twice, for AVX2 and for the baseline x86-64
// (SSE2), with the machine's best picked when the program loads (GCC's target_clones). The loops
// that use it read RGB or RGBA bytes three or four apart, which SSE2 cannot shuffle, so only the
// AVX2 copy is vectorised. Integer arithmetic only: both copies give the same bytes.
// render/CMakeLists.txt lets the vectoriser pay for loop epilogues in the files that use it.
// NOTE: not under ThreadSanitizer: the loader runs the clones' resolver (an ifunc) while it relocates
// the program, before TSan's runtime is set up, and TSan's instrumentation of that resolver crashes
// every program that links pdw_render (docs/sanitizers.md). The baseline copy gives the same bytes.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_THREAD__)
#define PDW_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PDW_VECTOR_CLONES
#endif
