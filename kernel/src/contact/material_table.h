#pragma once
/// Contact constants per material pair, mixed once at setup (docs/design.md section 1) so the step
/// loop never calls libm for them: E*, G*, the damping factor 2 sqrt(5/6) |beta|, mu_s, mu_r.

#include <cstdint>

#include "dem/scene_desc.h"
#include "memory/arena.h"

namespace dem {

struct PairParams {
  double eStar = 0.0;      ///< equivalent Young's modulus (unit: Pa)
  double gStar = 0.0;      ///< equivalent shear modulus (unit: Pa)
  double dampFactor = 0.0; ///< 2 sqrt(5/6) |beta|, beta from restitution (unit: 1)
  double shearRatio = 0.0; ///< sqrt(4 G* / E*) = sqrt(S_t / S_n) (unit: 1)
  double muS = 0.0;        ///< static friction (unit: 1)
  double muR = 0.0;        ///< rolling friction (unit: 1)
  bool defined = false;    ///< an [[interactions]] entry exists for this pair
};

struct MaterialTable {
  int count = 0;
  PairParams* pairs = nullptr;  ///< count x count, symmetric
  bool anyRolling = false;

  const PairParams& Pair(int a, int b) const { return pairs[a * count + b]; }
};

/// beta = ln(e) / sqrt(ln^2(e) + pi^2) (docs/design.md section 1; negative for e < 1).
double DampingRatio(double restitution);

void LayoutMaterialTable(Arena& arena, const SceneDesc& scene, MaterialTable& outTable);

}  // namespace dem
