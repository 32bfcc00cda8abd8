#pragma once
/// The one SIMD backend of this build, chosen at compile time by the DEM_SIMD cache variable
/// (DEM_SIMD_AVX512, DEM_SIMD_AVX2 or DEM_SIMD_SCALAR), exported into namespace dem as DoubleW,
/// MaskW and IntW with cLanes lanes. Each backend lives in its own namespace, so a test can also
/// include another one (simd_scalar.h compiles everywhere) without clashing.
///
/// Every backend offers the names of lane_math.h (Sqrt, Max, Min, Select, the arithmetic and
/// comparison operators) so hertz_mindlin.h instantiates for DoubleW unchanged, plus LoadW,
/// StoreW, LoadIntW, GatherW, GatherIntW, TailMaskW, MaskBitsW, AnyW, AllZeroW and MulAddW,
/// CompressStoreW, CompressStoreIntW and LaneIndexW,
/// and Row8 (eight doubles, one cache line) with LoadRow8, StoreRow8, + and the transposes
/// ColumnsToRows8 and RowsToColumns8 between eight DoubleW columns and cLanes rows, and
/// LoadRowColumns4 and StoreRows4 (four-double rows of the lanes' slots as columns and back).

#include <cstdint>
#include <type_traits>

#include "core/base.h"

#if defined(DEM_SIMD_AVX512)
#include "simd/simd_avx512.h"
namespace dem {
namespace simd = simd_avx512;
/// Name of the instruction set the kernel was built for.
inline constexpr const char* cSimdName = "AVX512";
}  // namespace dem
#elif defined(DEM_SIMD_AVX2)
#include "simd/simd_avx2.h"
namespace dem {
namespace simd = simd_avx2;
inline constexpr const char* cSimdName = "AVX2";
}  // namespace dem
#elif defined(DEM_SIMD_SCALAR)
#include "simd/simd_scalar.h"
namespace dem {
namespace simd = simd_scalar;
inline constexpr const char* cSimdName = "SCALAR";
}  // namespace dem
#else
#error "define one of DEM_SIMD_AVX512, DEM_SIMD_AVX2, DEM_SIMD_SCALAR (the DEM_SIMD cache variable)"
#endif

namespace dem {

using DoubleW = simd::DoubleW;
using MaskW = simd::MaskW;
using IntW = simd::IntW;

/// Lanes per wide register of this build (8, 4 or 8).
inline constexpr int cLanes = simd::cWidth;
static_assert(cLanes <= cLanePadding, "store arrays are padded to cLanePadding");
/// Vector registers of this build: 32 with AVX-512, 16 otherwise.
inline constexpr int cVectorRegisters = simd::cRegisters;

// The operators and the functions taking a wide type are found by argument-dependent lookup;
// these take only pointers or ints, so they are named here.
using Row8 = simd::Row8;
using simd::ColumnsToRows8;
using simd::LoadRow8;
using simd::LoadRowColumns4;
using simd::StoreRows4;
using simd::RowsToColumns8;
using simd::StoreRow8;
using simd::CompressStoreIntW;
using simd::CompressStoreW;
using simd::GatherIntW;
using simd::GatherW;
using simd::LoadIntW;
using simd::LaneIndexW;
using simd::LoadW;
using simd::StoreW;
using simd::TailMaskW;

/// cLanes consecutive doubles for DoubleW, one for double: lets a loop body be written once
/// for its wide part and its scalar tail.
template <class T>
inline T LoadLanes(const double* p) {
  if constexpr (std::is_same_v<T, double>) return *p;
  else return LoadW(p);
}
template <class T>
inline void StoreLanes(double* p, const T& v) {
  if constexpr (std::is_same_v<T, double>) *p = v;
  else StoreW(p, v);
}
/// The index type of T's lanes: IntW for DoubleW, one int32 for double.
template <class T>
using IndexLanes = std::conditional_t<std::is_same_v<T, double>, std::int32_t, IntW>;
/// cLanes consecutive int32 indices for DoubleW, one for double.
template <class T>
inline IndexLanes<T> LoadIndexLanes(const std::int32_t* p) {
  if constexpr (std::is_same_v<T, double>) return *p;
  else return LoadIntW(p);
}
/// base[index] per lane: GatherW for DoubleW, one load for double.
template <class T>
inline T GatherLanes(const double* base, const IndexLanes<T>& index) {
  if constexpr (std::is_same_v<T, double>) return base[index];
  else return GatherW(base, index);
}

}  // namespace dem
