#pragma once
/// The AVX-512 backend (F, DQ, VL): 8 doubles per __m512d, masks in __mmask8. Only exact IEEE
/// operations (add, sub, mul, div, sqrt) and bit selections, so each lane gives the bits of the
/// scalar code of lane_math.h. There is no FMA here: a * b + c is _mm512_mul_pd then
/// _mm512_add_pd, and DEM_DETERMINISTIC builds add -ffp-contract=off so the compiler does not
/// fuse them either. All operations use the default rounding mode (no embedded rounding).

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "core/base.h"

namespace dem::simd_avx512 {

/// Lanes per register of this backend.
inline constexpr int cWidth = 8;
/// Vector registers of the instruction set (for loops that keep several lane groups in flight).
inline constexpr int cRegisters = 32;

/// One bit per lane.
struct MaskW {
  __mmask8 m;
};

/// 8 int32 lanes (store slots, material indices).
struct IntW {
  __m256i v;
  IntW() = default;
  explicit IntW(__m256i x) : v(x) {}
  /// Broadcast.
  explicit IntW(std::int32_t x) : v(_mm256_set1_epi32(x)) {}
};

/// 8 double lanes.
struct DoubleW {
  using Scalar = double;
  __m512d v;
  DoubleW() = default;
  explicit DoubleW(__m512d x) : v(x) {}
  /// Broadcast.
  explicit DoubleW(double x) : v(_mm512_set1_pd(x)) {}
};

inline DoubleW operator+(DoubleW a, DoubleW b) { return DoubleW(_mm512_add_pd(a.v, b.v)); }
inline DoubleW operator-(DoubleW a, DoubleW b) { return DoubleW(_mm512_sub_pd(a.v, b.v)); }
inline DoubleW operator*(DoubleW a, DoubleW b) { return DoubleW(_mm512_mul_pd(a.v, b.v)); }
inline DoubleW operator/(DoubleW a, DoubleW b) { return DoubleW(_mm512_div_pd(a.v, b.v)); }
/// Flips the sign bit, as scalar -x does (0 - x would give +0, not -0, for x = +0).
inline DoubleW operator-(DoubleW a) { return DoubleW(_mm512_xor_pd(a.v, _mm512_set1_pd(-0.0))); }

// Ordered, quiet compares: false when either side is NaN, as the C++ operators (!= is unordered).
inline MaskW operator<(DoubleW a, DoubleW b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
inline MaskW operator<=(DoubleW a, DoubleW b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)}; }
inline MaskW operator>(DoubleW a, DoubleW b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
inline MaskW operator>=(DoubleW a, DoubleW b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)}; }
inline MaskW operator==(DoubleW a, DoubleW b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ)}; }
inline MaskW operator!=(DoubleW a, DoubleW b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_NEQ_UQ)}; }

inline MaskW operator&(MaskW a, MaskW b) { return {static_cast<__mmask8>(a.m & b.m)}; }
inline MaskW operator|(MaskW a, MaskW b) { return {static_cast<__mmask8>(a.m | b.m)}; }

/// The correctly rounded square root (vsqrtpd), never an rsqrt estimate. (The zero-masked form
/// with a full mask is the same instruction; it avoids GCC 12's false -Wmaybe-uninitialized.)
inline DoubleW Sqrt(DoubleW a) { return DoubleW(_mm512_maskz_sqrt_pd(0xFF, a.v)); }
/// Per lane `mask ? ifTrue : ifFalse` (blend takes its second source where the bit is set).
inline DoubleW Select(MaskW mask, DoubleW ifTrue, DoubleW ifFalse) {
  return DoubleW(_mm512_mask_blend_pd(mask.m, ifFalse.v, ifTrue.v));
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
inline DoubleW FusedMulAddW(DoubleW a, DoubleW b, DoubleW c) { return DoubleW(_mm512_fmadd_pd(a.v, b.v, c.v)); }
#endif

/// Lanes 0 .. lanes-1 set (0 <= lanes <= cWidth).
inline MaskW TailMaskW(int lanes) { return {static_cast<__mmask8>((1u << lanes) - 1u)}; }
/// Bit k set when lane k is set.
inline unsigned MaskBitsW(MaskW mask) { return mask.m; }
inline bool AnyW(MaskW mask) { return mask.m != 0; }
inline bool AllZeroW(MaskW mask) { return mask.m == 0; }
/// Every lane equals zero (either sign).
inline bool AllZeroW(DoubleW a) { return MaskBitsW(a == DoubleW(_mm512_setzero_pd())) == 0xFFu; }

/// Per lane the bitwise or of the two bit patterns (for testing bits, not arithmetic).
inline DoubleW BitOrW(DoubleW a, DoubleW b) {
  return DoubleW(_mm512_castsi512_pd(_mm512_or_si512(_mm512_castpd_si512(a.v), _mm512_castpd_si512(b.v))));
}
/// Bit k set when lane k has any bit set: only +0.0 is clear (-0.0 and NaN are not).
inline unsigned NonZeroBitsW(DoubleW a) {
  const __m512i bits = _mm512_castpd_si512(a.v);
  return _mm512_test_epi64_mask(bits, bits);
}

/// cWidth consecutive doubles, no alignment needed.
inline DoubleW LoadW(const double* p) { return DoubleW(_mm512_loadu_pd(p)); }
inline void StoreW(double* p, DoubleW a) { _mm512_storeu_pd(p, a.v); }
inline IntW LoadIntW(const std::int32_t* p) {
  return IntW(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
}
/// base[index[k]] per lane (vgatherdpd; the masked form with a zero source and a full mask, as
/// Sqrt, to keep GCC 12 quiet).
inline DoubleW GatherW(const double* base, IntW index) {
  return DoubleW(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, index.v, base, 8));
}
inline IntW GatherIntW(const std::int32_t* base, IntW index) {
  return IntW(_mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(base), index.v,
                                          _mm256_set1_epi32(-1), 4));
}
inline IntW operator+(IntW a, IntW b) { return IntW(_mm256_add_epi32(a.v, b.v)); }
inline IntW operator*(IntW a, IntW b) { return IntW(_mm256_mullo_epi32(a.v, b.v)); }

/// The lanes of `bits` (bit k: lane k) stored at out[0], out[1], ... in lane order (register
/// compress, then one store of all cWidth lanes: out must have room for them).
inline void CompressStoreW(double* out, DoubleW a, unsigned bits) {
  _mm512_storeu_pd(out, _mm512_maskz_compress_pd(static_cast<__mmask8>(bits), a.v));
}
inline void CompressStoreIntW(std::int32_t* out, IntW a, unsigned bits) {
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(static_cast<__mmask8>(bits), a.v));
}
/// Lanes k = 0 .. cWidth-1 hold first + k.
inline IntW LaneIndexW(std::int32_t first) {
  return IntW(_mm256_add_epi32(_mm256_set1_epi32(first), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
}

// ---- rows of eight doubles (one 64-byte line): a sphere's sums in the pair pass (sphere_sums.h).

/// Eight doubles, one cache line.
struct Row8 {
  __m512d v;
};
/// p must be 64-byte aligned.
inline Row8 LoadRow8(const double* p) { return {_mm512_load_pd(p)}; }
inline void StoreRow8(double* p, Row8 r) { _mm512_store_pd(p, r.v); }
inline Row8 operator+(Row8 a, Row8 b) { return {_mm512_add_pd(a.v, b.v)}; }

/// out[k] = lane k of in[0], ..., in[7]: the 8 x 8 transpose (its own inverse). Bit moves only;
/// the zero-masked forms with full masks are the plain instructions (GCC 12's false warning, as Sqrt).
DEM_ALWAYS_INLINE void Transpose8(const __m512d (&in)[8], __m512d (&out)[8]) {
  const auto unpackLo = [](__m512d a, __m512d b) { return _mm512_maskz_unpacklo_pd(0xFF, a, b); };
  const auto unpackHi = [](__m512d a, __m512d b) { return _mm512_maskz_unpackhi_pd(0xFF, a, b); };
  // 128-bit blocks 0 and 2 of a, then of b (0x88), or blocks 1 and 3 (0xDD).
  const auto even = [](__m512d a, __m512d b) { return _mm512_maskz_shuffle_f64x2(0xFF, a, b, 0x88); };
  const auto odd = [](__m512d a, __m512d b) { return _mm512_maskz_shuffle_f64x2(0xFF, a, b, 0xDD); };
  __m512d t[8], u[8];
  for (int k = 0; k < 8; k += 2) t[k] = unpackLo(in[k], in[k + 1]), t[k + 1] = unpackHi(in[k], in[k + 1]);
  for (int k = 0; k < 2; ++k) {
    u[k] = even(t[k], t[k + 2]), u[k + 2] = odd(t[k], t[k + 2]);
    u[k + 4] = even(t[k + 4], t[k + 6]), u[k + 6] = odd(t[k + 4], t[k + 6]);
  }
  for (int k = 0; k < 2; ++k) {
    out[k] = even(u[k], u[k + 4]), out[k + 4] = odd(u[k], u[k + 4]);
    out[k + 2] = even(u[k + 2], u[k + 6]), out[k + 6] = odd(u[k + 2], u[k + 6]);
  }
}
/// rows[k] = lane k of columns[0..8).
DEM_ALWAYS_INLINE void ColumnsToRows8(const DoubleW (&columns)[8], Row8 (&rows)[cWidth]) {
  const __m512d in[8] = {columns[0].v, columns[1].v, columns[2].v, columns[3].v,
                         columns[4].v, columns[5].v, columns[6].v, columns[7].v};
  __m512d out[8];
  Transpose8(in, out);
  for (int k = 0; k < 8; ++k) rows[k].v = out[k];
}
/// Lane k of columns[c] = element c of rows[k].
DEM_ALWAYS_INLINE void RowsToColumns8(const Row8 (&rows)[cWidth], DoubleW (&columns)[8]) {
  const __m512d in[8] = {rows[0].v, rows[1].v, rows[2].v, rows[3].v, rows[4].v, rows[5].v, rows[6].v, rows[7].v};
  __m512d out[8];
  Transpose8(in, out);
  for (int k = 0; k < 8; ++k) columns[k].v = out[k];
}

// ---- rows of four doubles (32 bytes): a sphere's place or motion as the pair pass loads it
// (store/kinematic_rows.h).

/// Lane k of columns[c] = rows[stride * slot[k] + c] for c < 4, each row 32-byte aligned: eight
/// 256-bit loads and eight shuffles in place of four gathers (about 2.5x faster here). Bit moves only.
DEM_ALWAYS_INLINE void LoadRowColumns4(const double* rows, int stride, const std::int32_t* slot, DoubleW (&columns)[4]) {
  // (No lambdas here: GCC does not inline them into the pass's large loop.)
  const std::ptrdiff_t step = stride;
  __m512d half[4];  // rows k and k + 2 (k = 0, 1, 4, 5) in the two halves of one register
  for (int h = 0; h < 4; ++h) {
    const int k = h < 2 ? h : h + 2;
    half[h] = _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(_mm256_load_pd(rows + step * slot[k])),
                                       _mm256_load_pd(rows + step * slot[k + 2]), 1);
  }
  // t0 = x0 x1 z0 z1 | x2 x3 z2 z3, t1 the same of y and w; t2, t3 of lanes 4 .. 7. The
  // zero-masked forms with full masks are the plain instructions (GCC 12's false warning, as Sqrt).
  const __m512d t0 = _mm512_maskz_unpacklo_pd(0xFF, half[0], half[1]);
  const __m512d t1 = _mm512_maskz_unpackhi_pd(0xFF, half[0], half[1]);
  const __m512d t2 = _mm512_maskz_unpacklo_pd(0xFF, half[2], half[3]);
  const __m512d t3 = _mm512_maskz_unpackhi_pd(0xFF, half[2], half[3]);
  // 128-bit blocks 0 and 2 of a, then of b (0x88), or blocks 1 and 3 (0xDD).
  columns[0].v = _mm512_maskz_shuffle_f64x2(0xFF, t0, t2, 0x88);
  columns[1].v = _mm512_maskz_shuffle_f64x2(0xFF, t1, t3, 0x88);
  columns[2].v = _mm512_maskz_shuffle_f64x2(0xFF, t0, t2, 0xDD);
  columns[3].v = _mm512_maskz_shuffle_f64x2(0xFF, t1, t3, 0xDD);
}
/// Rows from their columns: out[stride * k + c] = lane k of columns[c] for c < 4, each row 32-byte
/// aligned (the inverse of LoadRowColumns4 for consecutive slots). Bit moves only.
template <int kStride>
DEM_ALWAYS_INLINE void StoreRows4(double* out, const DoubleW (&columns)[4]) {
  // t0 = x0 y0 x2 y2 x4 y4 x6 y6, t1 the odd lanes; t2, t3 the same of z and w.
  const __m512d t0 = _mm512_maskz_unpacklo_pd(0xFF, columns[0].v, columns[1].v);
  const __m512d t1 = _mm512_maskz_unpackhi_pd(0xFF, columns[0].v, columns[1].v);
  const __m512d t2 = _mm512_maskz_unpacklo_pd(0xFF, columns[2].v, columns[3].v);
  const __m512d t3 = _mm512_maskz_unpackhi_pd(0xFF, columns[2].v, columns[3].v);
  // Blocks 0, 1 of a then of b (0x44), or blocks 2, 3 (0xEE): lanes 0 .. 3, or 4 .. 7.
  const __m512d evenLo = _mm512_maskz_shuffle_f64x2(0xFF, t0, t2, 0x44);  // x0y0 x2y2 z0w0 z2w2
  const __m512d oddLo = _mm512_maskz_shuffle_f64x2(0xFF, t1, t3, 0x44);   // x1y1 x3y3 z1w1 z3w3
  const __m512d evenHi = _mm512_maskz_shuffle_f64x2(0xFF, t0, t2, 0xEE);
  const __m512d oddHi = _mm512_maskz_shuffle_f64x2(0xFF, t1, t3, 0xEE);
  const __m512d pairs[4] = {_mm512_maskz_shuffle_f64x2(0xFF, evenLo, oddLo, 0x88),   // rows 0, 1
                            _mm512_maskz_shuffle_f64x2(0xFF, evenLo, oddLo, 0xDD),   // rows 2, 3
                            _mm512_maskz_shuffle_f64x2(0xFF, evenHi, oddHi, 0x88),   // rows 4, 5
                            _mm512_maskz_shuffle_f64x2(0xFF, evenHi, oddHi, 0xDD)};  // rows 6, 7
  for (int k = 0; k < 4; ++k) {
    if constexpr (kStride == 4) {
      _mm512_storeu_pd(out + 8 * k, pairs[k]);
    } else {
      _mm256_store_pd(out + kStride * 2 * k, _mm512_maskz_extractf64x4_pd(0xFF, pairs[k], 0));
      _mm256_store_pd(out + kStride * (2 * k + 1), _mm512_maskz_extractf64x4_pd(0xFF, pairs[k], 1));
    }
  }
}

// ---- float lanes (precision = "float"): 16 per __m512, the same exact-IEEE rules as DoubleW.

/// Lanes per float register of this backend: two DoubleW halves.
inline constexpr int cFloatWidth = 2 * cWidth;

/// One bit per float lane.
struct MaskFW {
  __mmask16 m;
};

/// 16 float lanes.
struct FloatW {
  using Scalar = float;
  __m512 v;
  FloatW() = default;
  explicit FloatW(__m512 x) : v(x) {}
  /// Broadcast.
  explicit FloatW(float x) : v(_mm512_set1_ps(x)) {}
};

inline FloatW operator+(FloatW a, FloatW b) { return FloatW(_mm512_add_ps(a.v, b.v)); }
inline FloatW operator-(FloatW a, FloatW b) { return FloatW(_mm512_sub_ps(a.v, b.v)); }
inline FloatW operator*(FloatW a, FloatW b) { return FloatW(_mm512_mul_ps(a.v, b.v)); }
inline FloatW operator/(FloatW a, FloatW b) { return FloatW(_mm512_div_ps(a.v, b.v)); }
inline FloatW operator-(FloatW a) { return FloatW(_mm512_xor_ps(a.v, _mm512_set1_ps(-0.0f))); }
inline MaskFW operator<(FloatW a, FloatW b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ)}; }
inline MaskFW operator>(FloatW a, FloatW b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_GT_OQ)}; }
inline MaskFW operator&(MaskFW a, MaskFW b) { return {static_cast<__mmask16>(a.m & b.m)}; }
/// The correctly rounded square root (vsqrtps), never an rsqrt estimate.
inline FloatW Sqrt(FloatW a) { return FloatW(_mm512_maskz_sqrt_ps(0xFFFF, a.v)); }
inline FloatW Select(MaskFW mask, FloatW ifTrue, FloatW ifFalse) {
  return FloatW(_mm512_mask_blend_ps(mask.m, ifFalse.v, ifTrue.v));
}
inline FloatW Max(FloatW a, FloatW b) { return Select(a > b, a, b); }
inline FloatW Min(FloatW a, FloatW b) { return Select(a < b, a, b); }
/// Lanes 0 .. lanes-1 set (0 <= lanes <= cFloatWidth).
inline MaskFW TailMaskFW(int lanes) { return {static_cast<__mmask16>((1u << lanes) - 1u)}; }
inline unsigned MaskBitsW(MaskFW mask) { return mask.m; }
inline bool AllZeroW(MaskFW mask) { return mask.m == 0; }
inline FloatW LoadW(const float* p) { return FloatW(_mm512_loadu_ps(p)); }
inline void StoreW(float* p, FloatW a) { _mm512_storeu_ps(p, a.v); }
/// Lanes 0..7 from lo, 8..15 from hi, each rounded to nearest as static_cast<float> does. (The
/// zero-masked forms with full masks are the same instructions; as in Sqrt, they keep GCC 12's
/// false -Wmaybe-uninitialized quiet.)
inline FloatW ToFloatW(DoubleW lo, DoubleW hi) {
  const __m512 low = _mm512_maskz_insertf32x8(0xFFFF, _mm512_setzero_ps(), _mm512_maskz_cvtpd_ps(0xFF, lo.v), 0);
  return FloatW(_mm512_maskz_insertf32x8(0xFFFF, low, _mm512_maskz_cvtpd_ps(0xFF, hi.v), 1));
}
/// Lanes 0..7 (half 0) or 8..15 (half 1) as doubles (exact).
inline DoubleW ToDoubleLoW(FloatW a) {
  return DoubleW(_mm512_maskz_cvtps_pd(0xFF, _mm512_maskz_extractf32x8_ps(0xFF, a.v, 0)));
}
inline DoubleW ToDoubleHiW(FloatW a) {
  return DoubleW(_mm512_maskz_cvtps_pd(0xFF, _mm512_maskz_extractf32x8_ps(0xFF, a.v, 1)));
}

}  // namespace dem::simd_avx512
