#pragma once
/// The material-pair constants of a batch of contacts, one PairParams row per lane: the table is
/// read as an array of doubles, row (material_i x count + material_j) x cParamStride.

#include <cstddef>
#include <cstdint>

#include "contact/hertz_mindlin.h"
#include "contact/material_table.h"
#include "simd/simd.h"

namespace dem {

static_assert(sizeof(PairParams) % sizeof(double) == 0, "PairParams must be a whole number of doubles");
inline constexpr std::int32_t cParamStride = static_cast<std::int32_t>(sizeof(PairParams) / sizeof(double));

/// Each lane's row index times cParamStride, from the two materials of its contact.
inline IntW ParamRowW(const MaterialTable& materials, IntW materialI, IntW materialJ) {
  return (materialI * IntW(materials.count) + materialJ) * IntW(cParamStride);
}

/// The first row's field at fieldOffset (offsetof(PairParams, field)), the base of a gather.
inline const double* ParamField(const MaterialTable& materials, std::size_t fieldOffset) {
  return reinterpret_cast<const double*>(reinterpret_cast<const char*>(materials.pairs) + fieldOffset);
}

inline DoubleW GatherParamW(const MaterialTable& materials, std::size_t fieldOffset, IntW row) {
  return GatherW(ParamField(materials, fieldOffset), row);
}

/// A material pair's contact-law constants in lane type T: double or float for one contact,
/// DoubleW broadcast for a batch whose contacts share the pair.
template <class T>
inline ContactLaw<T> LawOf(const PairParams& p) {
  return {T(p.eStar), T(p.gStar), T(p.dampFactor), T(p.shearRatio), T(p.muS)};
}

/// The contact law's constants per lane.
inline ContactLaw<DoubleW> GatherLawW(const MaterialTable& materials, IntW row) {
  return {GatherParamW(materials, offsetof(PairParams, eStar), row),
          GatherParamW(materials, offsetof(PairParams, gStar), row),
          GatherParamW(materials, offsetof(PairParams, dampFactor), row),
          GatherParamW(materials, offsetof(PairParams, shearRatio), row),
          GatherParamW(materials, offsetof(PairParams, muS), row)};
}

}  // namespace dem
