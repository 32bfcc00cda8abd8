#include "repose/repose_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "common/input_error.h"
#include "common/quat_rotate.h"
#include "repose/seeded_random.h"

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

/// Volume of one sphere (unit: m^3).
double SphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// Volume of the grain: its spheres less the lens each pair shares (exact for two spheres).
double GrainVolume(const GrainShape& shape) {
  double volume = 0.0;
  for (std::size_t i = 0; i < shape.spheres.size(); ++i) {
    const dem::ClumpSphere& a = shape.spheres[i];
    volume += SphereVolume(a.radius);
    for (std::size_t j = i + 1; j < shape.spheres.size(); ++j) {
      const dem::ClumpSphere& b = shape.spheres[j];
      const double d = std::hypot(a.offset.x - b.offset.x, a.offset.y - b.offset.y, a.offset.z - b.offset.z);
      const double r1 = a.radius, r2 = b.radius;
      if (d >= r1 + r2) continue;
      if (d <= std::fabs(r1 - r2)) {  // one inside the other
        volume -= SphereVolume(std::min(r1, r2));
        continue;
      }
      volume -= std::numbers::pi * (r1 + r2 - d) * (r1 + r2 - d) *
                (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) * (r1 - r2)) / (12.0 * d);
    }
  }
  return volume;
}

/// Refuses a tube too small for one grain (`margin`: a sphere's radius and the clearance; `reach`:
/// the grain's bounding radius), or for `count` grains of volume `solid` even once settled; what
/// can fit once settled is placed, if need be in the column above the tube.
void CheckTubeHolds(const FillRegion& region, double margin, double reach, double solid, std::int64_t count) {
  if (region.radius - margin <= 0.0 || region.height - margin <= margin || 2.0 * reach > 2.0 * region.radius)
    throw InputError("repose.cylinder_diameter: the tube is too small for one grain");
  const double tubeVolume = std::numbers::pi * region.radius * region.radius * region.height;
  const auto settledCapacity = static_cast<std::int64_t>(cSettledPacking * tubeVolume / solid);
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

}  // namespace

GrainShape TwoSphereGrain(double radius, double d) {
  GrainShape shape;
  if (d == 0.0) {
    shape.spheres.push_back({{0.0, 0.0, 0.0}, radius});
  } else {
    shape.spheres.push_back({{-0.5 * d, 0.0, 0.0}, radius});
    shape.spheres.push_back({{0.5 * d, 0.0, 0.0}, radius});
  }
  return shape;
}

std::vector<dem::BodyDesc> FillCylinder(const GrainShape& shape, std::int64_t count, const FillRegion& region,
                                        int material, std::uint64_t seed) {
  double reach = 0.0, maxRadius = 0.0;  // bounding radius of the grain about its reference point
  for (const dem::ClumpSphere& s : shape.spheres) {
    reach = std::max(reach, std::hypot(s.offset.x, s.offset.y, s.offset.z) + s.radius);
    maxRadius = std::max(maxRadius, s.radius);
  }
  // Centres are drawn where a grain could fit in some orientation; each sphere is then checked
  // against the tube itself, so a long grain may lie close along the wall.
  const double margin = maxRadius + region.clearance;
  const double across = region.radius - margin;
  CheckTubeHolds(region, margin, reach, GrainVolume(shape), count);

  SeededRandom random(seed);
  double columnTop = region.height;  // grows by a tube height each time random insertion stalls
  int layers = 1;
  std::vector<Placed> placedSpheres;
  placedSpheres.reserve(static_cast<std::size_t>(count) * shape.spheres.size());
  auto makeGrid = [&] {
    PlacementGrid grid(FillRegion{region.radius, columnTop, region.clearance}, 2.0 * maxRadius + region.clearance,
                       count * static_cast<std::int64_t>(shape.spheres.size()));
    for (const Placed& s : placedSpheres) grid.Add(s);
    return grid;
  };
  PlacementGrid grid = makeGrid();
  double bottom = margin;  // new grains are drawn in [bottom, columnTop - margin]: the tube, then each new layer
  auto inside = [&](const Placed& p) {
    return std::hypot(p.x, p.z) + p.r <= region.radius - region.clearance && p.y - p.r >= region.clearance &&
           p.y + p.r <= columnTop - region.clearance;
  };

  std::vector<dem::BodyDesc> bodies;
  bodies.reserve(static_cast<std::size_t>(count));
  std::vector<Placed> candidate(shape.spheres.size());
  for (std::int64_t placed = 0; placed < count;) {
    bool done = false;
    for (int attempt = 0; attempt < cTriesPerGrain && !done; ++attempt) {
      // Uniform over the disc (sqrt of a uniform radius) and the height.
      const double rho = across * std::sqrt(random.Uniform());
      const double phi = 2.0 * std::numbers::pi * random.Uniform();
      const dem::Vec3 centre{rho * std::cos(phi), random.Uniform(bottom, columnTop - margin), rho * std::sin(phi)};
      const dem::Quat q = shape.spheres.size() > 1 ? RandomOrientation(random) : dem::Quat{};
      bool free = true;
      for (std::size_t k = 0; k < shape.spheres.size() && free; ++k) {
        const dem::Vec3 o = Rotate(q, shape.spheres[k].offset);
        candidate[k] = {centre.x + o.x, centre.y + o.y, centre.z + o.z, shape.spheres[k].radius};
        free = inside(candidate[k]) && !grid.Overlaps(candidate[k], region.clearance);
      }
      if (!free) continue;
      for (const Placed& s : candidate) {
        grid.Add(s);
        placedSpheres.push_back(s);
      }
      bodies.push_back(GrainBody(shape, material, centre, q));
      done = true;
    }
    if (done) {
      ++placed;
      continue;
    }
    // Stalled: the rest go in a virtual column above the tube's top, a tube height at a time; they
    // fall into the open tube while it settles. The paper's fill never gets here, so its grains
    // (and its bits) are those of the plain fill.
    if (layers == cMaxLayers) {
      throw InputError("repose.total_mass: random insertion placed only " + std::to_string(placed) + " of the " +
                       std::to_string(count) + " grains in the tube and " + std::to_string(cMaxLayers - 1) +
                       " tube heights above it; lower repose.total_mass or repose.count, or raise "
                       "repose.cylinder_height");
    }
    bottom = columnTop + margin;
    columnTop += region.height;
    ++layers;
    grid = makeGrid();
  }
  return bodies;
}

}  // namespace repose
