#include "contact/material_table.h"

#include <cmath>
#include <numbers>

namespace dem {

double DampingRatio(double restitution) {
  const double logE = std::log(restitution);
  return logE / std::sqrt(logE * logE + std::numbers::pi * std::numbers::pi);
}

void LayoutMaterialTable(Arena& arena, const SceneDesc& scene, MaterialTable& outTable) {
  outTable.count = static_cast<int>(scene.materials.size());
  outTable.pairs = arena.Allocate<PairParams>(outTable.count * outTable.count);
  outTable.anyRolling = false;
  if (outTable.pairs == nullptr) return;
  for (const InteractionDesc& it : scene.interactions) {
    const MaterialDesc& a = scene.materials[static_cast<std::size_t>(it.materialA)];
    const MaterialDesc& b = scene.materials[static_cast<std::size_t>(it.materialB)];
    // Young's modulus from the table's shear modulus: E = 2 G (1 + nu).
    const double youngA = 2.0 * a.shearModulus * (1.0 + a.poisson);
    const double youngB = 2.0 * b.shearModulus * (1.0 + b.poisson);
    PairParams p;
    p.eStar = 1.0 / ((1.0 - a.poisson * a.poisson) / youngA + (1.0 - b.poisson * b.poisson) / youngB);
    p.gStar = 1.0 / ((2.0 - a.poisson) / a.shearModulus + (2.0 - b.poisson) / b.shearModulus);
    p.dampFactor = 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(DampingRatio(it.restitution));
    p.shearRatio = std::sqrt(4.0 * p.gStar / p.eStar);
    p.muS = it.staticFriction;
    p.muR = it.rollingFriction;
    p.defined = true;
    outTable.pairs[it.materialA * outTable.count + it.materialB] = p;
    outTable.pairs[it.materialB * outTable.count + it.materialA] = p;
    outTable.anyRolling = outTable.anyRolling || p.muR > 0.0;
  }
}

}  // namespace dem
