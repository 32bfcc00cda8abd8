#pragma once
/// The AVX2 backend: 4 doubles per __m256d. Only exact IEEE operations (add, sub, mul, div, sqrt)
/// and bit selections, so each lane gives the bits of the scalar code of lane_math.h. There is no
/// FMA here: a * b + c is _mm256_mul_pd then _mm256_add_pd, and DEM_DETERMINISTIC builds add
/// -ffp-contract=off so the compiler does not fuse them either.

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "core/base.h"

namespace dem::simd_avx2 {

/// Lanes per register of this backend.
inline constexpr int cWidth = 4;
/// Vector registers of the instruction set (for loops that keep several lane groups in flight).
inline constexpr int cRegisters = 16;

/// Per lane all-ones (true) or all-zero (false) bits, as the AVX compares return them.
struct MaskW {
  __m256d v;
};

/// 4 int32 lanes (store slots, material indices).
struct IntW {
  __m128i v;
  IntW() = default;
  explicit IntW(__m128i x) : v(x) {}
  /// Broadcast.
  explicit IntW(std::int32_t x) : v(_mm_set1_epi32(x)) {}
};

/// 4 double lanes.
struct DoubleW {
  using Scalar = double;
  __m256d v;
  DoubleW() = default;
  explicit DoubleW(__m256d x) : v(x) {}
  /// Broadcast.
  explicit DoubleW(double x) : v(_mm256_set1_pd(x)) {}
};

inline DoubleW operator+(DoubleW a, DoubleW b) { return DoubleW(_mm256_add_pd(a.v, b.v)); }
inline DoubleW operator-(DoubleW a, DoubleW b) { return DoubleW(_mm256_sub_pd(a.v, b.v)); }
inline DoubleW operator*(DoubleW a, DoubleW b) { return DoubleW(_mm256_mul_pd(a.v, b.v)); }
inline DoubleW operator/(DoubleW a, DoubleW b) { return DoubleW(_mm256_div_pd(a.v, b.v)); }
/// Flips the sign bit, as scalar -x does (0 - x would give +0, not -0, for x = +0).
inline DoubleW operator-(DoubleW a) { return DoubleW(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))); }

// Ordered, quiet compares: false when either side is NaN, as the C++ operators (!= is unordered).
inline MaskW operator<(DoubleW a, DoubleW b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline MaskW operator<=(DoubleW a, DoubleW b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)}; }
inline MaskW operator>(DoubleW a, DoubleW b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline MaskW operator>=(DoubleW a, DoubleW b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)}; }
inline MaskW operator==(DoubleW a, DoubleW b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)}; }
inline MaskW operator!=(DoubleW a, DoubleW b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)}; }

inline MaskW operator&(MaskW a, MaskW b) { return {_mm256_and_pd(a.v, b.v)}; }
inline MaskW operator|(MaskW a, MaskW b) { return {_mm256_or_pd(a.v, b.v)}; }

/// The correctly rounded square root (vsqrtpd), never an rsqrt estimate.
inline DoubleW Sqrt(DoubleW a) { return DoubleW(_mm256_sqrt_pd(a.v)); }
/// Per lane `mask ? ifTrue : ifFalse` (blendv reads the sign bit of each mask lane).
inline DoubleW Select(MaskW mask, DoubleW ifTrue, DoubleW ifFalse) {
  return DoubleW(_mm256_blendv_pd(ifFalse.v, ifTrue.v, mask.v));
}
/// Per lane `a > b ? a : b`, exactly as lane_math.h (b when either is NaN, b for +0 vs -0).
/// Written as compare and blend so it states the scalar rule itself rather than relying on
/// vmaxpd's operand order surviving the compiler.
inline DoubleW Max(DoubleW a, DoubleW b) { return Select(a > b, a, b); }
/// Per lane `a < b ? a : b`, exactly as lane_math.h.
inline DoubleW Min(DoubleW a, DoubleW b) { return Select(a < b, a, b); }

/// a * b + c rounded twice (a multiply, then an add).
inline DoubleW MulAddW(DoubleW a, DoubleW b, DoubleW c) { return a * b + c; }
#if !defined(DEM_DETERMINISTIC)
/// a * b + c rounded once; only in non-deterministic builds.
inline DoubleW FusedMulAddW(DoubleW a, DoubleW b, DoubleW c) { return DoubleW(_mm256_fmadd_pd(a.v, b.v, c.v)); }
#endif

/// Lanes 0 .. lanes-1 set (0 <= lanes <= cWidth).
inline MaskW TailMaskW(int lanes) {
  return {_mm256_cmp_pd(_mm256_set_pd(3.0, 2.0, 1.0, 0.0), _mm256_set1_pd(static_cast<double>(lanes)), _CMP_LT_OQ)};
}
/// Bit k set when lane k is set.
inline unsigned MaskBitsW(MaskW mask) { return static_cast<unsigned>(_mm256_movemask_pd(mask.v)); }
inline bool AnyW(MaskW mask) { return MaskBitsW(mask) != 0; }
inline bool AllZeroW(MaskW mask) { return MaskBitsW(mask) == 0; }
/// Every lane equals zero (either sign).
inline bool AllZeroW(DoubleW a) { return MaskBitsW(a == DoubleW(_mm256_setzero_pd())) == 0xFu; }

/// Per lane the bitwise or of the two bit patterns (for testing bits, not arithmetic).
inline DoubleW BitOrW(DoubleW a, DoubleW b) { return DoubleW(_mm256_or_pd(a.v, b.v)); }
/// Bit k set when lane k has any bit set: only +0.0 is clear (-0.0 and NaN are not).
inline unsigned NonZeroBitsW(DoubleW a) {
  const __m256i zero = _mm256_cmpeq_epi64(_mm256_castpd_si256(a.v), _mm256_setzero_si256());
  return ~static_cast<unsigned>(_mm256_movemask_pd(_mm256_castsi256_pd(zero))) & 0xFu;
}

/// cWidth consecutive doubles, no alignment needed.
inline DoubleW LoadW(const double* p) { return DoubleW(_mm256_loadu_pd(p)); }
inline void StoreW(double* p, DoubleW a) { _mm256_storeu_pd(p, a.v); }
inline IntW LoadIntW(const std::int32_t* p) { return IntW(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))); }
/// base[index[k]] per lane. Four scalar loads and inserts rather than vgatherdpd: the gather is
/// microcoded on AMD Zen (and slowed by the GDS mitigation on recent Intel parts); on Zen 1 the
/// whole pair pass ran about 7% faster this way. The compiler extracts each index once and
/// shares it between the gathers of one index vector. The bits are the same either way.
inline DoubleW GatherW(const double* base, IntW index) {
  const int i0 = _mm_cvtsi128_si32(index.v), i1 = _mm_extract_epi32(index.v, 1);
  const int i2 = _mm_extract_epi32(index.v, 2), i3 = _mm_extract_epi32(index.v, 3);
  return DoubleW(_mm256_set_pd(base[i3], base[i2], base[i1], base[i0]));
}
inline IntW GatherIntW(const std::int32_t* base, IntW index) {
  const int i0 = _mm_cvtsi128_si32(index.v), i1 = _mm_extract_epi32(index.v, 1);
  const int i2 = _mm_extract_epi32(index.v, 2), i3 = _mm_extract_epi32(index.v, 3);
  return IntW(_mm_set_epi32(base[i3], base[i2], base[i1], base[i0]));
}
inline IntW operator+(IntW a, IntW b) { return IntW(_mm_add_epi32(a.v, b.v)); }
inline IntW operator*(IntW a, IntW b) { return IntW(_mm_mullo_epi32(a.v, b.v)); }

/// For each 4-bit lane set, the int32 permutation that moves its lanes to the front in order
/// (doubles: two int32 halves per lane).
struct CompressTables {
  alignas(32) std::int32_t doubles[16][8];
  alignas(16) std::int32_t ints[16][4];
  constexpr CompressTables() : doubles{}, ints{} {
    for (int bits = 0; bits < 16; ++bits) {
      int to = 0;
      for (int k = 0; k < 4; ++k)
        if (bits >> k & 1) {
          doubles[bits][2 * to] = 2 * k, doubles[bits][2 * to + 1] = 2 * k + 1;
          ints[bits][to++] = k;
        }
    }
  }
};
inline constexpr CompressTables cCompress{};

/// The lanes of `bits` (bit k: lane k) stored at out[0], out[1], ... in lane order (a table
/// permutation, then one store of all cWidth lanes: out must have room for them).
inline void CompressStoreW(double* out, DoubleW a, unsigned bits) {
  const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(cCompress.doubles[bits]));
  _mm256_storeu_pd(out, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(a.v), order)));
}
inline void CompressStoreIntW(std::int32_t* out, IntW a, unsigned bits) {
  const __m128i order = _mm_load_si128(reinterpret_cast<const __m128i*>(cCompress.ints[bits]));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out),
                   _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(a.v), order)));
}
/// Lanes k = 0 .. cWidth-1 hold first + k.
inline IntW LaneIndexW(std::int32_t first) {
  return IntW(_mm_add_epi32(_mm_set1_epi32(first), _mm_setr_epi32(0, 1, 2, 3)));
}

// ---- rows of eight doubles (one 64-byte line): a sphere's sums in the pair pass (sphere_sums.h).

/// Eight doubles, one cache line, as two halves.
struct Row8 {
  __m256d lo, hi;
};
/// p must be 64-byte aligned.
inline Row8 LoadRow8(const double* p) { return {_mm256_load_pd(p), _mm256_load_pd(p + 4)}; }
inline void StoreRow8(double* p, Row8 r) { _mm256_store_pd(p, r.lo), _mm256_store_pd(p + 4, r.hi); }
inline Row8 operator+(Row8 a, Row8 b) { return {_mm256_add_pd(a.lo, b.lo), _mm256_add_pd(a.hi, b.hi)}; }

/// out[k] = lane k of in[0], ..., in[3]: the 4 x 4 transpose (its own inverse). Bit moves only.
DEM_ALWAYS_INLINE void Transpose4(const __m256d (&in)[4], __m256d (&out)[4]) {
  const __m256d t0 = _mm256_unpacklo_pd(in[0], in[1]), t1 = _mm256_unpackhi_pd(in[0], in[1]);
  const __m256d t2 = _mm256_unpacklo_pd(in[2], in[3]), t3 = _mm256_unpackhi_pd(in[2], in[3]);
  out[0] = _mm256_permute2f128_pd(t0, t2, 0x20), out[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  out[2] = _mm256_permute2f128_pd(t0, t2, 0x31), out[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}
/// rows[k] = lane k of columns[0..8).
DEM_ALWAYS_INLINE void ColumnsToRows8(const DoubleW (&columns)[8], Row8 (&rows)[cWidth]) {
  __m256d lo[4], hi[4];
  Transpose4({columns[0].v, columns[1].v, columns[2].v, columns[3].v}, lo);
  Transpose4({columns[4].v, columns[5].v, columns[6].v, columns[7].v}, hi);
  for (int k = 0; k < 4; ++k) rows[k] = {lo[k], hi[k]};
}
/// Lane k of columns[c] = element c of rows[k].
DEM_ALWAYS_INLINE void RowsToColumns8(const Row8 (&rows)[cWidth], DoubleW (&columns)[8]) {
  __m256d lo[4], hi[4];
  Transpose4({rows[0].lo, rows[1].lo, rows[2].lo, rows[3].lo}, lo);
  Transpose4({rows[0].hi, rows[1].hi, rows[2].hi, rows[3].hi}, hi);
  for (int k = 0; k < 4; ++k) columns[k] = DoubleW(lo[k]), columns[k + 4] = DoubleW(hi[k]);
}

// ---- rows of four doubles (32 bytes): a sphere's place or motion as the pair pass loads it
// (store/kinematic_rows.h).

/// Lane k of columns[c] = rows[stride * slot[k] + c] for c < 4, each row 32-byte aligned: four
/// loads and the 4 x 4 transpose in place of four gathers. Bit moves only.
DEM_ALWAYS_INLINE void LoadRowColumns4(const double* rows, int stride, const std::int32_t* slot, DoubleW (&columns)[4]) {
  const std::ptrdiff_t step = stride;
  __m256d out[4];
  Transpose4({_mm256_load_pd(rows + step * slot[0]), _mm256_load_pd(rows + step * slot[1]),
              _mm256_load_pd(rows + step * slot[2]), _mm256_load_pd(rows + step * slot[3])},
             out);
  for (int c = 0; c < 4; ++c) columns[c] = DoubleW(out[c]);
}
/// Rows from their columns: out[stride * k + c] = lane k of columns[c] for c < 4, each row 32-byte
/// aligned (the inverse of LoadRowColumns4 for consecutive slots). Bit moves only.
template <int kStride>
DEM_ALWAYS_INLINE void StoreRows4(double* out, const DoubleW (&columns)[4]) {
  __m256d rows[4];
  Transpose4({columns[0].v, columns[1].v, columns[2].v, columns[3].v}, rows);
  for (int k = 0; k < 4; ++k) _mm256_store_pd(out + kStride * k, rows[k]);
}

// ---- float lanes (precision = "float"): 8 per __m256, the same exact-IEEE rules as DoubleW.

/// Lanes per float register of this backend: two DoubleW halves.
inline constexpr int cFloatWidth = 2 * cWidth;

/// Per float lane all-ones (true) or all-zero (false) bits.
struct MaskFW {
  __m256 v;
};

/// 8 float lanes.
struct FloatW {
  using Scalar = float;
  __m256 v;
  FloatW() = default;
  explicit FloatW(__m256 x) : v(x) {}
  /// Broadcast.
  explicit FloatW(float x) : v(_mm256_set1_ps(x)) {}
};

inline FloatW operator+(FloatW a, FloatW b) { return FloatW(_mm256_add_ps(a.v, b.v)); }
inline FloatW operator-(FloatW a, FloatW b) { return FloatW(_mm256_sub_ps(a.v, b.v)); }
inline FloatW operator*(FloatW a, FloatW b) { return FloatW(_mm256_mul_ps(a.v, b.v)); }
inline FloatW operator/(FloatW a, FloatW b) { return FloatW(_mm256_div_ps(a.v, b.v)); }
inline FloatW operator-(FloatW a) { return FloatW(_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))); }
inline MaskFW operator<(FloatW a, FloatW b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
inline MaskFW operator>(FloatW a, FloatW b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
inline MaskFW operator&(MaskFW a, MaskFW b) { return {_mm256_and_ps(a.v, b.v)}; }
/// The correctly rounded square root (vsqrtps), never an rsqrt estimate.
inline FloatW Sqrt(FloatW a) { return FloatW(_mm256_sqrt_ps(a.v)); }
inline FloatW Select(MaskFW mask, FloatW ifTrue, FloatW ifFalse) {
  return FloatW(_mm256_blendv_ps(ifFalse.v, ifTrue.v, mask.v));
}
inline FloatW Max(FloatW a, FloatW b) { return Select(a > b, a, b); }
inline FloatW Min(FloatW a, FloatW b) { return Select(a < b, a, b); }
/// Lanes 0 .. lanes-1 set (0 <= lanes <= cFloatWidth).
inline MaskFW TailMaskFW(int lanes) {
  return {_mm256_cmp_ps(_mm256_set_ps(7.f, 6.f, 5.f, 4.f, 3.f, 2.f, 1.f, 0.f),
                        _mm256_set1_ps(static_cast<float>(lanes)), _CMP_LT_OQ)};
}
inline unsigned MaskBitsW(MaskFW mask) { return static_cast<unsigned>(_mm256_movemask_ps(mask.v)); }
inline bool AllZeroW(MaskFW mask) { return MaskBitsW(mask) == 0; }
inline FloatW LoadW(const float* p) { return FloatW(_mm256_loadu_ps(p)); }
inline void StoreW(float* p, FloatW a) { _mm256_storeu_ps(p, a.v); }
/// Lanes 0..3 from lo, 4..7 from hi, each rounded to nearest as static_cast<float> does.
inline FloatW ToFloatW(DoubleW lo, DoubleW hi) { return FloatW(_mm256_set_m128(_mm256_cvtpd_ps(hi.v), _mm256_cvtpd_ps(lo.v))); }
/// Lanes 0..3 (half 0) or 4..7 (half 1) as doubles (exact).
inline DoubleW ToDoubleLoW(FloatW a) { return DoubleW(_mm256_cvtps_pd(_mm256_castps256_ps128(a.v))); }
inline DoubleW ToDoubleHiW(FloatW a) { return DoubleW(_mm256_cvtps_pd(_mm256_extractf128_ps(a.v, 1))); }

}  // namespace dem::simd_avx2
