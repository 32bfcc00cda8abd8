#include "repose/repose_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "common/input_error.h"
#include "common/quat_rotate.h"
#include "dem/clump_volume.h"
#include "repose/seeded_random.h"
#include "scene/grain_sizes.h"

namespace repose {

namespace {

/// Tries per grain before the fill gives up: at the paper's 22% a try succeeds about two times
/// in three, so reaching this many means the region is effectively full.
constexpr int cTriesPerGrain = 2000;

/// Solid fraction of a settled random pack of spheres (random close packing is about 0.64; a
/// poured pile of grains stays looser): a fill above it cannot sit in the tube at all.
constexpr double cSettledPacking = 0.6;

/// The tube and at most this many tube heights in all of virtual column above it.
constexpr int cMaxLayers = 8;

std::string FormatFraction(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

struct Placed {
  double x, y, z, r;
};

/// Uniform random rotation (Shoemake 1992, "Uniform random rotations", Graphics Gems III).
dem::Quat RandomOrientation(SeededRandom& random) {
  const double u1 = random.Uniform(), u2 = random.Uniform(), u3 = random.Uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
  return {b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)};
}

/// Spheres placed so far, bucketed in a uniform grid over the region's bounding box.
class PlacementGrid {
 public:
  PlacementGrid(const FillRegion& region, double cell, std::int64_t capacity)
      : mCell(cell), mMin(-region.radius) {
    mNx = static_cast<std::int64_t>(std::ceil(2.0 * region.radius / cell)) + 1;
    mNy = static_cast<std::int64_t>(std::ceil(region.height / cell)) + 1;
    mHead.assign(static_cast<std::size_t>(mNx * mNy * mNx), -1);
    mNext.reserve(static_cast<std::size_t>(capacity));
    mSpheres.reserve(static_cast<std::size_t>(capacity));
  }

  bool Overlaps(const Placed& s, double clearance) const {
    const std::int64_t cx = Index(s.x - mMin, mNx), cy = Index(s.y, mNy), cz = Index(s.z - mMin, mNx);
    for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, mNy - 1); ++y)
      for (std::int64_t z = std::max<std::int64_t>(cz - 1, 0); z <= std::min(cz + 1, mNx - 1); ++z)
        for (std::int64_t x = std::max<std::int64_t>(cx - 1, 0); x <= std::min(cx + 1, mNx - 1); ++x)
          for (std::int32_t k = mHead[Cell(x, y, z)]; k >= 0; k = mNext[static_cast<std::size_t>(k)]) {
            const Placed& o = mSpheres[static_cast<std::size_t>(k)];
            const double dx = o.x - s.x, dy = o.y - s.y, dz = o.z - s.z, reach = o.r + s.r + clearance;
            if (dx * dx + dy * dy + dz * dz < reach * reach) return true;
          }
    return false;
  }

  void Add(const Placed& s) {
    const std::size_t cell = Cell(Index(s.x - mMin, mNx), Index(s.y, mNy), Index(s.z - mMin, mNx));
    mNext.push_back(mHead[cell]);
    mHead[cell] = static_cast<std::int32_t>(mSpheres.size());
    mSpheres.push_back(s);
  }

 private:
  std::int64_t Index(double offset, std::int64_t n) const {
    const auto i = static_cast<std::int64_t>(std::floor(offset / mCell));
    return std::min(std::max<std::int64_t>(i, 0), n - 1);
  }
  std::size_t Cell(std::int64_t x, std::int64_t y, std::int64_t z) const {
    return static_cast<std::size_t>((y * mNx + z) * mNx + x);
  }

  double mCell, mMin;
  std::int64_t mNx = 0, mNy = 0;
  std::vector<std::int32_t> mHead, mNext;
  std::vector<Placed> mSpheres;
};

/// Refuses a tube too small for one grain (`margin`: the largest sphere's radius and the clearance;
/// `reach`: the largest grain's bounding radius), or for `count` grains of total volume `solid`
/// even once settled; what can fit once settled is placed, if need be in the column above the tube.
void CheckTubeHolds(const FillRegion& region, double margin, double reach, double solid, std::int64_t count) {
  if (region.radius - margin <= 0.0 || region.height - margin <= margin || 2.0 * reach > 2.0 * region.radius)
    throw InputError("repose.cylinder_diameter: the tube is too small for one grain");
  const double tubeVolume = std::numbers::pi * region.radius * region.radius * region.height;
  const auto settledCapacity = static_cast<std::int64_t>(cSettledPacking * tubeVolume / (solid / static_cast<double>(count)));
  if (count > settledCapacity) {
    throw InputError("repose.total_mass: the tube holds only about " + std::to_string(settledCapacity) + " of the " +
                     std::to_string(count) + " grains asked for even when settled (solid fraction " +
                     FormatFraction(cSettledPacking) + "); lower repose.total_mass or repose.count, or raise "
                     "repose.cylinder_height or repose.scale");
  }
}

/// A grain of `shape` at `centre` in orientation `q`: a plain sphere when the shape is one sphere
/// at its reference point, else a clump.
dem::BodyDesc GrainBody(const GrainShape& shape, int material, const dem::Vec3& centre, const dem::Quat& q) {
  dem::BodyDesc body;
  body.material = material;
  if (shape.spheres.size() == 1 && shape.spheres[0].offset.x == 0.0 && shape.spheres[0].offset.y == 0.0 &&
      shape.spheres[0].offset.z == 0.0) {
    body.radius = shape.spheres[0].radius;
  } else {
    body.spheres = shape.spheres;
  }
  body.position = centre;
  body.orientation = q;
  return body;
}

/// What the fill needs of a shape: how far its spheres reach from its reference point, and the
/// band kept free of centres at the tube's shell, floor and top (its largest sphere and the clearance).
struct ShapeReach {
  double reach = 0.0, maxRadius = 0.0, margin = 0.0;
};

ShapeReach ReachOf(const GrainShape& shape, double clearance) {
  ShapeReach out;
  for (const dem::ClumpSphere& s : shape.spheres) {
    out.reach = std::max(out.reach, std::hypot(s.offset.x, s.offset.y, s.offset.z) + s.radius);
    out.maxRadius = std::max(out.maxRadius, s.radius);
  }
  out.margin = out.maxRadius + clearance;
  return out;
}

/// Random sequential addition into the tube and, once it stalls, into layers of a virtual column.
class Filler {
 public:
  Filler(const std::vector<GrainShape>& shapes, const FillRegion& region, std::int64_t spheres, std::uint64_t seed)
      : mShapes(shapes), mRegion(region), mRandom(seed), mColumnTop(region.height), mSphereCapacity(spheres) {
    for (const GrainShape& shape : shapes) {
      mReach.push_back(ReachOf(shape, region.clearance));
      mCellRadius = std::max(mCellRadius, mReach.back().maxRadius);
    }
    mPlacedSpheres.reserve(static_cast<std::size_t>(spheres));
    mGrid = MakeGrid();
  }

  /// Places one grain of shape `k` in the current layer; false when cTriesPerGrain tries all failed.
  bool TryPlace(std::size_t k, int material, std::vector<dem::BodyDesc>& bodies) {
    const GrainShape& shape = mShapes[k];
    const ShapeReach& reach = mReach[k];
    // Centres are drawn where a grain could fit in some orientation; each sphere is then checked
    // against the tube itself, so a long grain may lie close along the wall.
    const double across = mRegion.radius - reach.margin;
    mCandidate.resize(shape.spheres.size());
    for (int attempt = 0; attempt < cTriesPerGrain; ++attempt) {
      // Uniform over the disc (sqrt of a uniform radius) and the height.
      const double rho = across * std::sqrt(mRandom.Uniform());
      const double phi = 2.0 * std::numbers::pi * mRandom.Uniform();
      const dem::Vec3 centre{rho * std::cos(phi), mRandom.Uniform(mLayerBase + reach.margin, mColumnTop - reach.margin),
                             rho * std::sin(phi)};
      const dem::Quat q = shape.spheres.size() > 1 ? RandomOrientation(mRandom) : dem::Quat{};
      bool free = true;
      for (std::size_t s = 0; s < shape.spheres.size() && free; ++s) {
        const dem::Vec3 o = Rotate(q, shape.spheres[s].offset);
        mCandidate[s] = {centre.x + o.x, centre.y + o.y, centre.z + o.z, shape.spheres[s].radius};
        free = Inside(mCandidate[s]) && !mGrid.Overlaps(mCandidate[s], mRegion.clearance);
      }
      if (!free) continue;
      for (const Placed& s : mCandidate) {
        mGrid.Add(s);
        mPlacedSpheres.push_back(s);
      }
      bodies.push_back(GrainBody(shape, material, centre, q));
      return true;
    }
    return false;
  }

  /// Opens one more tube height of column above the last; false when cMaxLayers are open.
  bool AddLayer() {
    if (mLayers == cMaxLayers) return false;
    mLayerBase = mColumnTop;
    mColumnTop += mRegion.height;
    ++mLayers;
    mGrid = MakeGrid();
    return true;
  }

 private:
  PlacementGrid MakeGrid() const {
    PlacementGrid grid(FillRegion{mRegion.radius, mColumnTop, mRegion.clearance}, 2.0 * mCellRadius + mRegion.clearance,
                       mSphereCapacity);
    for (const Placed& s : mPlacedSpheres) grid.Add(s);
    return grid;
  }

  bool Inside(const Placed& p) const {
    return std::hypot(p.x, p.z) + p.r <= mRegion.radius - mRegion.clearance && p.y - p.r >= mRegion.clearance &&
           p.y + p.r <= mColumnTop - mRegion.clearance;
  }

  const std::vector<GrainShape>& mShapes;
  FillRegion mRegion;
  SeededRandom mRandom;
  std::vector<ShapeReach> mReach;
  double mCellRadius = 0.0;
  double mLayerBase = 0.0;  ///< new grains are drawn above this: the floor, then each new layer's bottom
  double mColumnTop;        ///< grows by a tube height each time random insertion stalls
  int mLayers = 1;
  std::int64_t mSphereCapacity;
  std::vector<Placed> mPlacedSpheres, mCandidate;
  PlacementGrid mGrid{FillRegion{}, 1.0, 0};
};

}  // namespace

GrainShape TwoSphereGrain(double radius, double d) {
  GrainShape shape;
  shape.spheres = TwoSpheres(radius, d);
  shape.volume = dem::UnionVolume(shape.spheres);
  return shape;
}

std::vector<dem::BodyDesc> FillCylinder(const std::vector<GrainShape>& shapes, const std::vector<std::int32_t>& order,
                                        const FillRegion& region, int material, std::uint64_t seed) {
  const auto count = static_cast<std::int64_t>(order.size());
  double margin = 0.0, reach = 0.0, solid = 0.0;
  std::int64_t spheres = 0;
  for (const std::int32_t k : order) {
    const GrainShape& shape = shapes[static_cast<std::size_t>(k)];
    const ShapeReach r = ReachOf(shape, region.clearance);
    margin = std::max(margin, r.margin), reach = std::max(reach, r.reach);
    solid += shape.volume;
    spheres += static_cast<std::int64_t>(shape.spheres.size());
  }
  CheckTubeHolds(region, margin, reach, solid, count);

  Filler filler(shapes, region, spheres, seed);
  std::vector<dem::BodyDesc> bodies;
  bodies.reserve(order.size());
  for (std::int64_t placed = 0; placed < count;) {
    if (filler.TryPlace(static_cast<std::size_t>(order[static_cast<std::size_t>(placed)]), material, bodies)) {
      ++placed;
      continue;
    }
    // Stalled: the rest go in a virtual column above the tube's top, a tube height at a time; they
    // fall into the open tube while it settles. The paper's fill never gets here, so its grains
    // (and its bits) are those of the plain fill.
    if (!filler.AddLayer()) {
      throw InputError("repose.total_mass: random insertion placed only " + std::to_string(placed) + " of the " +
                       std::to_string(count) + " grains in the tube and " + std::to_string(cMaxLayers - 1) +
                       " tube heights above it; lower repose.total_mass or repose.count, or raise "
                       "repose.cylinder_height");
    }
  }
  return bodies;
}

std::vector<dem::BodyDesc> FillCylinder(const GrainShape& shape, std::int64_t count, const FillRegion& region,
                                        int material, std::uint64_t seed) {
  return FillCylinder({shape}, std::vector<std::int32_t>(static_cast<std::size_t>(count), 0), region, material, seed);
}

}  // namespace repose
