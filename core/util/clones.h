/* clones.h - one function compiled twice, for the baseline CPU and for AVX2, the better one
 * chosen at load time (GCC target_clones, an ifunc). For the hot loops written as arrays
 * over the four wheels (vhcl_eom.c) or over the checked quantities (sim.c): AVX2 does four
 * doubles per instruction where the x86-64 baseline (SSE2) does two. The clones compute
 * the same operations in the same order (C11 mode: no contraction to FMA), so the results
 * are bit-identical whichever runs. Empty where the compiler or the target cannot (clang,
 * other CPUs) and under the address sanitizer (its interceptors and ifuncs do not mix). */
#ifndef CMSIM_UTIL_CLONES_H
#define CMSIM_UTIL_CLONES_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(CMU_NO_CLONES)
#define CMU_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CMU_CLONES
#endif

/* a small loop of known bounds unrolled whole (before a for statement) */
#if defined(__GNUC__) && !defined(__clang__)
#define CMU_UNROLL _Pragma("GCC unroll 8")
#elif defined(__clang__)
#define CMU_UNROLL _Pragma("unroll")
#else
#define CMU_UNROLL
#endif

#endif
