#pragma once
/// Kernel-wide basics: assertions that stay on in RelWithDebInfo, restrict, inlining, alignment.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#if defined(__GNUC__) || defined(__clang__)
#define DEM_RESTRICT __restrict__
#define DEM_LIKELY(x) __builtin_expect(!!(x), 1)
#define DEM_UNLIKELY(x) __builtin_expect(!!(x), 0)
#define DEM_ALWAYS_INLINE inline __attribute__((always_inline))
/// After a lambda's parameter list: a loop body GCC would otherwise call out of line.
#define DEM_INLINE_LAMBDA __attribute__((always_inline))
#else
#define DEM_RESTRICT
#define DEM_LIKELY(x) (x)
#define DEM_UNLIKELY(x) (x)
#define DEM_ALWAYS_INLINE inline
#define DEM_INLINE_LAMBDA
#endif

/// A broken kernel invariant: print where and abort (never used for bad input, which throws).
#define DEM_ASSERT(cond)                                                                \
  do {                                                                                  \
    if (DEM_UNLIKELY(!(cond))) {                                                        \
      std::fprintf(stderr, "dem: assertion failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (0)

namespace dem {

/// Cache line and widest SIMD register; every array in the arena starts on this boundary.
inline constexpr std::size_t cArenaAlignment = 64;
/// Arrays are padded to a multiple of this many elements so wide loops need no scalar tail.
inline constexpr std::int64_t cLanePadding = 8;

inline constexpr std::int64_t PadToLanes(std::int64_t n) {
  return (n + cLanePadding - 1) / cLanePadding * cLanePadding;
}

}  // namespace dem
