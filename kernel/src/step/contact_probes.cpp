// World::DeepestOverlap, World::ElasticEnergy and World::WallWork: probes for the host's watchdog,
// outside the step. The first two read the current positions, the neighbour pairs and the wall
// candidate lists (which together hold every contact there can be until the next rebuild); the
// third reads the moving walls' work, which the wall pass sums beside the forces. None writes, so
// calling them changes no bits.

#include <cmath>

#include "dem/world.h"
#include "step/worldimpl.h"

namespace dem {

namespace {

/// A centre's distance to a wall: a plane's signed distance (behind it is negative, so a centre
/// sunk through the floor counts as more than R deep), a tube's distance to its shell (the nearest
/// point of the shell, as WithinReach measures it in contact/wall_geometry.h).
double WallDistance(const Wall& w, double x, double y, double z) {
  const double rx = x - (w.px + w.ox), ry = y - (w.py + w.oy), rz = z - (w.pz + w.oz);
  const double along = rx * w.nx + ry * w.ny + rz * w.nz;
  if (w.type == EWallType::Plane) return along;
  const double qx = rx - along * w.nx, qy = ry - along * w.ny, qz = rz - along * w.nz;
  const double radialGap = std::sqrt(qx * qx + qy * qy + qz * qz) - w.radius;
  const double beyond = along < 0.0 ? -along : (along > w.height ? along - w.height : 0.0);
  return std::sqrt(radialGap * radialGap + beyond * beyond);
}

}  // namespace

DeepestContact World::DeepestOverlap() const {
  const WorldImpl& w = *mImpl;
  const ParticleStore& s = w.store;
  DeepestContact deepest;
  double deepestRatio = 0.0;
  const auto bodyOf = [&](std::int32_t slot) { return w.BodyIdOfSlot(slot); };
  const auto offer = [&](std::int64_t a, std::int64_t b, double overlap, double radius) {
    // A NaN overlap never wins here; the watchdog finds non-finite positions on its own.
    if (radius > 0.0 && overlap / radius > deepestRatio) {
      deepestRatio = overlap / radius;
      deepest = {a, b, overlap, radius};
    }
  };
  for (std::int64_t p = 0; p < w.pairs.count; ++p) {
    const std::int32_t i = w.pairs.a[p], j = w.pairs.b[p];
    const double dx = s.posX[j] - s.posX[i], dy = s.posY[j] - s.posY[i], dz = s.posZ[j] - s.posZ[i];
    const double overlap = s.radius[i] + s.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    offer(bodyOf(i), bodyOf(j), overlap, std::fmin(s.radius[i], s.radius[j]));
  }
  for (int k = 0; k < w.walls.count; ++k) {
    const Wall& wall = w.walls.walls[k];
    const std::int32_t* slots = w.wallCandidates.slots + static_cast<std::int64_t>(k) * w.wallCandidates.stride;
    for (std::int64_t c = 0; c < w.wallCandidates.count[k]; ++c) {
      const std::int32_t i = slots[c];
      offer(bodyOf(i), -1 - k, s.radius[i] - WallDistance(wall, s.posX[i], s.posY[i], s.posZ[i]), s.radius[i]);
    }
  }
  return deepest;
}

double World::ElasticEnergy() const {
  const WorldImpl& w = *mImpl;
  const ParticleStore& s = w.store;
  // Hertz's normal spring holds (8/15) E* sqrt(R*) delta^(5/2) (the integral of (4/3) E* sqrt(R*) delta^(3/2)).
  const auto hertz = [](double eStar, double rStar, double overlap) {
    return overlap > 0.0 ? 8.0 / 15.0 * eStar * std::sqrt(rStar) * std::pow(overlap, 2.5) : 0.0;
  };
  double energy = 0.0;
  for (std::int64_t p = 0; p < w.pairs.count; ++p) {
    const std::int32_t i = w.pairs.a[p], j = w.pairs.b[p];
    const double dx = s.posX[j] - s.posX[i], dy = s.posY[j] - s.posY[i], dz = s.posZ[j] - s.posZ[i];
    const double overlap = s.radius[i] + s.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    const double rStar = s.radius[i] * s.radius[j] / (s.radius[i] + s.radius[j]);
    energy += hertz(w.materials.Pair(s.material[i], s.material[j]).eStar, rStar, overlap);
  }
  for (int k = 0; k < w.walls.count; ++k) {
    const Wall& wall = w.walls.walls[k];
    const std::int32_t* slots = w.wallCandidates.slots + static_cast<std::int64_t>(k) * w.wallCandidates.stride;
    for (std::int64_t c = 0; c < w.wallCandidates.count[k]; ++c) {
      const std::int32_t i = slots[c];
      const double overlap = s.radius[i] - WallDistance(wall, s.posX[i], s.posY[i], s.posZ[i]);
      energy += hertz(w.materials.Pair(s.material[i], wall.material).eStar, s.radius[i], overlap);
    }
  }
  return energy;
}

double World::WallWork() const { return mImpl->wallWork; }

}  // namespace dem
