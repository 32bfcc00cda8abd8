#pragma once
/// The portable backend: a plain struct of 8 doubles with the interface of the AVX types, so a
/// scalar build batches pairs 8 at a time, with the same padding and tail handling as AVX-512
/// (Box2D's "width 4 anyway" lesson). Every operation is a loop over the lanes that applies the
/// scalar expression of lane_math.h, so each lane gives the bits of the plain double code.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/base.h"

namespace dem::simd_scalar {

/// Lanes per register of this backend.
inline constexpr int cWidth = 8;
/// Vector registers of the instruction set (for loops that keep several lane groups in flight).
inline constexpr int cRegisters = 16;

/// One boolean per lane.
struct MaskW {
  bool m[cWidth];
};

/// 8 int32 lanes (store slots, material indices).
struct IntW {
  std::int32_t v[cWidth];
  IntW() = default;
  /// Broadcast.
  explicit IntW(std::int32_t x) {
    for (int k = 0; k < cWidth; ++k) v[k] = x;
  }
};

/// 8 double lanes.
struct DoubleW {
  using Scalar = double;
  double v[cWidth];
  DoubleW() = default;
  /// Broadcast.
  explicit DoubleW(double x) {
    for (int k = 0; k < cWidth; ++k) v[k] = x;
  }
};

#define DEM_SIMD_SCALAR_BINARY(op)                                    \
  inline DoubleW operator op(const DoubleW& a, const DoubleW& b) {    \
    DoubleW r;                                                        \
    for (int k = 0; k < cWidth; ++k) r.v[k] = a.v[k] op b.v[k];       \
    return r;                                                         \
  }
DEM_SIMD_SCALAR_BINARY(+)
DEM_SIMD_SCALAR_BINARY(-)
DEM_SIMD_SCALAR_BINARY(*)
DEM_SIMD_SCALAR_BINARY(/)
#undef DEM_SIMD_SCALAR_BINARY

inline DoubleW operator-(const DoubleW& a) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = -a.v[k];
  return r;
}

#define DEM_SIMD_SCALAR_COMPARE(op)                                   \
  inline MaskW operator op(const DoubleW& a, const DoubleW& b) {      \
    MaskW r;                                                          \
    for (int k = 0; k < cWidth; ++k) r.m[k] = a.v[k] op b.v[k];       \
    return r;                                                         \
  }
DEM_SIMD_SCALAR_COMPARE(<)
DEM_SIMD_SCALAR_COMPARE(<=)
DEM_SIMD_SCALAR_COMPARE(>)
DEM_SIMD_SCALAR_COMPARE(>=)
DEM_SIMD_SCALAR_COMPARE(==)
DEM_SIMD_SCALAR_COMPARE(!=)
#undef DEM_SIMD_SCALAR_COMPARE

inline MaskW operator&(const MaskW& a, const MaskW& b) {
  MaskW r;
  for (int k = 0; k < cWidth; ++k) r.m[k] = a.m[k] && b.m[k];
  return r;
}
inline MaskW operator|(const MaskW& a, const MaskW& b) {
  MaskW r;
  for (int k = 0; k < cWidth; ++k) r.m[k] = a.m[k] || b.m[k];
  return r;
}

inline DoubleW Sqrt(const DoubleW& a) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = std::sqrt(a.v[k]);
  return r;
}
/// Per lane `mask ? ifTrue : ifFalse`.
inline DoubleW Select(const MaskW& mask, const DoubleW& ifTrue, const DoubleW& ifFalse) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = mask.m[k] ? ifTrue.v[k] : ifFalse.v[k];
  return r;
}
/// Per lane `a > b ? a : b`, as lane_math.h.
inline DoubleW Max(const DoubleW& a, const DoubleW& b) { return Select(a > b, a, b); }
/// Per lane `a < b ? a : b`, as lane_math.h.
inline DoubleW Min(const DoubleW& a, const DoubleW& b) { return Select(a < b, a, b); }

/// a * b + c rounded twice (a multiply, then an add).
inline DoubleW MulAddW(const DoubleW& a, const DoubleW& b, const DoubleW& c) { return a * b + c; }
#if !defined(DEM_DETERMINISTIC)
/// a * b + c rounded once; only in non-deterministic builds.
inline DoubleW FusedMulAddW(const DoubleW& a, const DoubleW& b, const DoubleW& c) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = std::fma(a.v[k], b.v[k], c.v[k]);
  return r;
}
#endif

/// Lanes 0 .. lanes-1 set (0 <= lanes <= cWidth).
inline MaskW TailMaskW(int lanes) {
  MaskW r;
  for (int k = 0; k < cWidth; ++k) r.m[k] = k < lanes;
  return r;
}
/// Bit k set when lane k is set.
inline unsigned MaskBitsW(const MaskW& mask) {
  unsigned bits = 0;
  for (int k = 0; k < cWidth; ++k) bits |= static_cast<unsigned>(mask.m[k]) << k;
  return bits;
}
inline bool AnyW(const MaskW& mask) { return MaskBitsW(mask) != 0; }
inline bool AllZeroW(const MaskW& mask) { return MaskBitsW(mask) == 0; }
/// Every lane equals zero (either sign).
inline bool AllZeroW(const DoubleW& a) { return MaskBitsW(a == DoubleW(0.0)) == (1u << cWidth) - 1; }

/// Per lane the bitwise or of the two bit patterns (for testing bits, not arithmetic).
inline DoubleW BitOrW(const DoubleW& a, const DoubleW& b) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k)
    r.v[k] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(a.v[k]) | std::bit_cast<std::uint64_t>(b.v[k]));
  return r;
}
/// Bit k set when lane k has any bit set: only +0.0 is clear (-0.0 and NaN are not).
inline unsigned NonZeroBitsW(const DoubleW& a) {
  unsigned bits = 0;
  for (int k = 0; k < cWidth; ++k) bits |= static_cast<unsigned>(std::bit_cast<std::uint64_t>(a.v[k]) != 0) << k;
  return bits;
}

/// cWidth consecutive doubles, no alignment needed.
inline DoubleW LoadW(const double* p) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = p[k];
  return r;
}
inline void StoreW(double* p, const DoubleW& a) {
  for (int k = 0; k < cWidth; ++k) p[k] = a.v[k];
}
inline IntW LoadIntW(const std::int32_t* p) {
  IntW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = p[k];
  return r;
}
/// base[index[k]] per lane.
inline DoubleW GatherW(const double* base, const IntW& index) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = base[index.v[k]];
  return r;
}
inline IntW GatherIntW(const std::int32_t* base, const IntW& index) {
  IntW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = base[index.v[k]];
  return r;
}
inline IntW operator+(const IntW& a, const IntW& b) {
  IntW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = a.v[k] + b.v[k];
  return r;
}
inline IntW operator*(const IntW& a, const IntW& b) {
  IntW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = a.v[k] * b.v[k];
  return r;
}

/// The lanes of `bits` (bit k: lane k) stored at out[0], out[1], ... in lane order (out has room
/// for cWidth lanes, as the AVX backends need).
inline void CompressStoreW(double* out, const DoubleW& a, unsigned bits) {
  int to = 0;
  for (int k = 0; k < cWidth; ++k)
    if (bits >> k & 1u) out[to++] = a.v[k];
}
inline void CompressStoreIntW(std::int32_t* out, const IntW& a, unsigned bits) {
  int to = 0;
  for (int k = 0; k < cWidth; ++k)
    if (bits >> k & 1u) out[to++] = a.v[k];
}
/// Lanes k = 0 .. cWidth-1 hold first + k.
inline IntW LaneIndexW(std::int32_t first) {
  IntW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = first + k;
  return r;
}

// ---- rows of eight doubles (one 64-byte line): a sphere's sums in the pair pass (sphere_sums.h).

/// Eight doubles, one cache line.
struct Row8 {
  double v[8];
};
inline Row8 LoadRow8(const double* p) {
  Row8 r;
  for (int k = 0; k < 8; ++k) r.v[k] = p[k];
  return r;
}
inline void StoreRow8(double* p, const Row8& r) {
  for (int k = 0; k < 8; ++k) p[k] = r.v[k];
}
inline Row8 operator+(const Row8& a, const Row8& b) {
  Row8 r;
  for (int k = 0; k < 8; ++k) r.v[k] = a.v[k] + b.v[k];
  return r;
}
/// rows[k] = lane k of columns[0..8).
inline void ColumnsToRows8(const DoubleW (&columns)[8], Row8 (&rows)[cWidth]) {
  for (int k = 0; k < cWidth; ++k)
    for (int c = 0; c < 8; ++c) rows[k].v[c] = columns[c].v[k];
}
/// Lane k of columns[c] = element c of rows[k].
inline void RowsToColumns8(const Row8 (&rows)[cWidth], DoubleW (&columns)[8]) {
  for (int k = 0; k < cWidth; ++k)
    for (int c = 0; c < 8; ++c) columns[c].v[k] = rows[k].v[c];
}

// ---- rows of four doubles (32 bytes): a sphere's place or motion as the pair pass loads it
// (store/kinematic_rows.h).

/// Lane k of columns[c] = rows[stride * slot[k] + c] for c < 4.
DEM_ALWAYS_INLINE void LoadRowColumns4(const double* rows, int stride, const std::int32_t* slot, DoubleW (&columns)[4]) {
  for (int k = 0; k < cWidth; ++k)
    for (int c = 0; c < 4; ++c) columns[c].v[k] = rows[static_cast<std::ptrdiff_t>(stride) * slot[k] + c];
}
/// Rows from their columns: out[stride * k + c] = lane k of columns[c] for c < 4.
template <int kStride>
DEM_ALWAYS_INLINE void StoreRows4(double* out, const DoubleW (&columns)[4]) {
  for (int k = 0; k < cWidth; ++k)
    for (int c = 0; c < 4; ++c) out[kStride * k + c] = columns[c].v[k];
}

// ---- float lanes (precision = "float"): 16 floats, each lane the plain float expression.

/// Lanes per float register of this backend: two DoubleW halves, as in the AVX backends.
inline constexpr int cFloatWidth = 2 * cWidth;

/// One boolean per float lane.
struct MaskFW {
  bool m[cFloatWidth];
};

/// 16 float lanes.
struct FloatW {
  using Scalar = float;
  float v[cFloatWidth];
  FloatW() = default;
  /// Broadcast.
  explicit FloatW(float x) {
    for (int k = 0; k < cFloatWidth; ++k) v[k] = x;
  }
};

#define DEM_SIMD_SCALAR_FLOAT_BINARY(op)                              \
  inline FloatW operator op(const FloatW& a, const FloatW& b) {       \
    FloatW r;                                                         \
    for (int k = 0; k < cFloatWidth; ++k) r.v[k] = a.v[k] op b.v[k];  \
    return r;                                                         \
  }
DEM_SIMD_SCALAR_FLOAT_BINARY(+)
DEM_SIMD_SCALAR_FLOAT_BINARY(-)
DEM_SIMD_SCALAR_FLOAT_BINARY(*)
DEM_SIMD_SCALAR_FLOAT_BINARY(/)
#undef DEM_SIMD_SCALAR_FLOAT_BINARY

inline FloatW operator-(const FloatW& a) {
  FloatW r;
  for (int k = 0; k < cFloatWidth; ++k) r.v[k] = -a.v[k];
  return r;
}
inline MaskFW operator<(const FloatW& a, const FloatW& b) {
  MaskFW r;
  for (int k = 0; k < cFloatWidth; ++k) r.m[k] = a.v[k] < b.v[k];
  return r;
}
inline MaskFW operator>(const FloatW& a, const FloatW& b) {
  MaskFW r;
  for (int k = 0; k < cFloatWidth; ++k) r.m[k] = a.v[k] > b.v[k];
  return r;
}
inline MaskFW operator&(const MaskFW& a, const MaskFW& b) {
  MaskFW r;
  for (int k = 0; k < cFloatWidth; ++k) r.m[k] = a.m[k] && b.m[k];
  return r;
}
inline FloatW Sqrt(const FloatW& a) {
  FloatW r;
  for (int k = 0; k < cFloatWidth; ++k) r.v[k] = std::sqrt(a.v[k]);
  return r;
}
inline FloatW Select(const MaskFW& mask, const FloatW& ifTrue, const FloatW& ifFalse) {
  FloatW r;
  for (int k = 0; k < cFloatWidth; ++k) r.v[k] = mask.m[k] ? ifTrue.v[k] : ifFalse.v[k];
  return r;
}
inline FloatW Max(const FloatW& a, const FloatW& b) { return Select(a > b, a, b); }
inline FloatW Min(const FloatW& a, const FloatW& b) { return Select(a < b, a, b); }
/// Lanes 0 .. lanes-1 set (0 <= lanes <= cFloatWidth).
inline MaskFW TailMaskFW(int lanes) {
  MaskFW r;
  for (int k = 0; k < cFloatWidth; ++k) r.m[k] = k < lanes;
  return r;
}
inline unsigned MaskBitsW(const MaskFW& mask) {
  unsigned bits = 0;
  for (int k = 0; k < cFloatWidth; ++k) bits |= static_cast<unsigned>(mask.m[k]) << k;
  return bits;
}
inline bool AllZeroW(const MaskFW& mask) { return MaskBitsW(mask) == 0; }
inline FloatW LoadW(const float* p) {
  FloatW r;
  for (int k = 0; k < cFloatWidth; ++k) r.v[k] = p[k];
  return r;
}
inline void StoreW(float* p, const FloatW& a) {
  for (int k = 0; k < cFloatWidth; ++k) p[k] = a.v[k];
}
/// Lanes 0..7 from lo, 8..15 from hi, each rounded as static_cast<float>.
inline FloatW ToFloatW(const DoubleW& lo, const DoubleW& hi) {
  FloatW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = static_cast<float>(lo.v[k]), r.v[cWidth + k] = static_cast<float>(hi.v[k]);
  return r;
}
/// Lanes 0..7 (lo) or 8..15 (hi) as doubles (exact).
inline DoubleW ToDoubleLoW(const FloatW& a) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = a.v[k];
  return r;
}
inline DoubleW ToDoubleHiW(const FloatW& a) {
  DoubleW r;
  for (int k = 0; k < cWidth; ++k) r.v[k] = a.v[cWidth + k];
  return r;
}

}  // namespace dem::simd_scalar
