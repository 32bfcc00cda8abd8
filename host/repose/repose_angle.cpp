#include "repose/repose_angle.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "repose/seeded_random.h"

namespace repose {

namespace {

struct DisjointSets {
  std::vector<std::int64_t> parent;
  explicit DisjointSets(std::int64_t n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  std::int64_t Find(std::int64_t a) {
    while (parent[static_cast<std::size_t>(a)] != a) {
      parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
      a = parent[static_cast<std::size_t>(a)];
    }
    return a;
  }
  // The smaller root wins, so the labelling does not depend on the order of the unions.
  void Join(std::int64_t a, std::int64_t b) {
    a = Find(a), b = Find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

/// Links grains whose spheres are within the gap rule; returns each grain's cluster label.
std::vector<std::int64_t> ClusterGrains(const std::vector<PileSphere>& spheres, std::int64_t grains,
                                        double gapRatio) {
  DisjointSets sets(grains);
  double maxRadius = 0.0, minRadius = INFINITY;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const PileSphere& s : spheres) {
    maxRadius = std::max(maxRadius, s.radius), minRadius = std::min(minRadius, s.radius);
    const double at[3] = {s.x, s.y, s.z};
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], at[k]), hi[k] = std::max(hi[k], at[k]);
  }
  // When every two centres are within the smallest reach (a gap wider than the spread, as the
  // "no exclusion" reading), all grains are one cluster, labelled 0 as the unions would leave
  // them; the buckets below would hold every sphere in one cell and test all N^2 pairs.
  const double span2 = (hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                       (hi[2] - lo[2]) * (hi[2] - lo[2]);
  const double leastReach = 2.0 * minRadius * (1.0 + 0.5 * gapRatio);
  if (span2 < leastReach * leastReach) return std::vector<std::int64_t>(static_cast<std::size_t>(grains), 0);
  const double cell = 2.0 * maxRadius * (1.0 + 0.5 * gapRatio);
  auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (static_cast<std::uint64_t>(x + (1 << 20)) << 42) ^ (static_cast<std::uint64_t>(y + (1 << 20)) << 21) ^
           static_cast<std::uint64_t>(z + (1 << 20));
  };
  auto cellOf = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
  std::unordered_map<std::uint64_t, std::vector<std::int64_t>> buckets;
  for (std::size_t i = 0; i < spheres.size(); ++i)
    buckets[key(cellOf(spheres[i].x), cellOf(spheres[i].y), cellOf(spheres[i].z))].push_back(static_cast<std::int64_t>(i));
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const PileSphere& a = spheres[i];
    const std::int64_t cx = cellOf(a.x), cy = cellOf(a.y), cz = cellOf(a.z);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto found = buckets.find(key(cx + dx, cy + dy, cz + dz));
          if (found == buckets.end()) continue;
          for (std::int64_t j : found->second) {
            const PileSphere& b = spheres[static_cast<std::size_t>(j)];
            const double reach = (a.radius + b.radius) * (1.0 + 0.5 * gapRatio);
            const double ex = b.x - a.x, ey = b.y - a.y, ez = b.z - a.z;
            if (ex * ex + ey * ey + ez * ez < reach * reach) sets.Join(a.grain, b.grain);
          }
        }
  }
  std::vector<std::int64_t> label(static_cast<std::size_t>(grains));
  for (std::int64_t g = 0; g < grains; ++g) label[static_cast<std::size_t>(g)] = sets.Find(g);
  return label;
}

struct Circle {
  double x = 0, z = 0, r2 = -1;
  bool Holds(double px, double pz) const {
    const double dx = px - x, dz = pz - z;
    return dx * dx + dz * dz <= r2 * (1.0 + 1e-12) + 1e-30;
  }
};

Circle Around(double ax, double az, double bx, double bz) {
  const double x = 0.5 * (ax + bx), z = 0.5 * (az + bz);
  return {x, z, (ax - x) * (ax - x) + (az - z) * (az - z)};
}

Circle Around(double ax, double az, double bx, double bz, double cx, double cz) {
  const double d = 2.0 * (ax * (bz - cz) + bx * (cz - az) + cx * (az - bz));
  if (std::fabs(d) < 1e-300) {  // collinear: the widest pair spans them
    Circle c = Around(ax, az, bx, bz);
    for (const Circle& o : {Around(ax, az, cx, cz), Around(bx, bz, cx, cz)})
      if (o.r2 > c.r2) c = o;
    return c;
  }
  const double a2 = ax * ax + az * az, b2 = bx * bx + bz * bz, c2 = cx * cx + cz * cz;
  const double x = (a2 * (bz - cz) + b2 * (cz - az) + c2 * (az - bz)) / d;
  const double z = (a2 * (cx - bx) + b2 * (ax - cx) + c2 * (bx - ax)) / d;
  return {x, z, (ax - x) * (ax - x) + (az - z) * (az - z)};
}

/// Smallest circle around the points (Welzl's algorithm in its iterative form, after a seeded
/// shuffle that makes its expected cost linear and its result independent of the input order).
Circle SmallestEnclosingCircle(std::vector<std::pair<double, double>> p) {
  SeededRandom random(12345);
  for (std::size_t i = p.size(); i > 1; --i) std::swap(p[i - 1], p[random.NextBits() % i]);
  Circle c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (c.r2 >= 0 && c.Holds(p[i].first, p[i].second)) continue;
    c = {p[i].first, p[i].second, 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (c.Holds(p[j].first, p[j].second)) continue;
      c = Around(p[i].first, p[i].second, p[j].first, p[j].second);
      for (std::size_t k = 0; k < j; ++k)
        if (!c.Holds(p[k].first, p[k].second))
          c = Around(p[i].first, p[i].second, p[j].first, p[j].second, p[k].first, p[k].second);
    }
  }
  return c;
}

double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace

PileAngles MeasurePileAngles(const std::vector<PileSphere>& spheres, std::int64_t grains, double gapRatio,
                             const std::vector<GrainCentre>* centres, std::vector<std::uint8_t>* outInPile) {
  PileAngles out;
  if (spheres.empty() || grains == 0) return out;
  const std::vector<std::int64_t> label = ClusterGrains(spheres, grains, gapRatio);
  std::vector<std::int64_t> size(static_cast<std::size_t>(grains), 0);
  for (std::int64_t g = 0; g < grains; ++g) ++size[static_cast<std::size_t>(label[static_cast<std::size_t>(g)])];
  // Largest cluster; ties go to the lowest label, so the choice is deterministic.
  const std::int64_t pile = std::max_element(size.begin(), size.end()) - size.begin();
  out.pileGrains = size[static_cast<std::size_t>(pile)];
  out.excludedGrains = grains - out.pileGrains;

  std::vector<const PileSphere*> members;
  std::vector<std::pair<double, double>> footprint;
  if (outInPile != nullptr) {
    outInPile->clear();
    for (const PileSphere& s : spheres) outInPile->push_back(label[static_cast<std::size_t>(s.grain)] == pile ? 1 : 0);
  }
  for (const PileSphere& s : spheres)
    if (label[static_cast<std::size_t>(s.grain)] == pile) {
      members.push_back(&s);
      footprint.emplace_back(s.x, s.z);
    }
  const Circle circle = SmallestEnclosingCircle(std::move(footprint));
  out.x0 = circle.x, out.z0 = circle.z;
  out.footprintRadius = std::sqrt(std::max(circle.r2, 0.0));
  double topRadius = 0.0;
  for (const PileSphere* s : members) {
    if (std::fabs(s->y) > out.yMax) out.yMax = std::fabs(s->y), topRadius = s->radius;
    out.xMax = std::max(out.xMax, std::fabs(s->x - out.x0));
    out.zMax = std::max(out.zMax, std::fabs(s->z - out.z0));
  }
  const auto meanAngle = [](double y, double x, double z) {
    return 0.5 * (Degrees(std::atan2(y, x)) + Degrees(std::atan2(y, z)));
  };
  out.alphaXDeg = Degrees(std::atan2(out.yMax, out.xMax));
  out.alphaZDeg = Degrees(std::atan2(out.yMax, out.zMax));
  out.alphaDeg = 0.5 * (out.alphaXDeg + out.alphaZDeg);
  out.alphaTopDeg = meanAngle(out.yMax + topRadius, out.xMax, out.zMax);
  if (centres != nullptr) {
    double y = 0.0, x = 0.0, z = 0.0;
    for (std::int64_t g = 0; g < grains; ++g) {
      if (label[static_cast<std::size_t>(g)] != pile) continue;
      const GrainCentre& c = (*centres)[static_cast<std::size_t>(g)];
      y = std::max(y, std::fabs(c.y)), x = std::max(x, std::fabs(c.x - out.x0)), z = std::max(z, std::fabs(c.z - out.z0));
    }
    out.alphaComDeg = meanAngle(y, x, z);
  }

  // Surface profile: the highest centre in each ring one diameter wide.
  double ringWidth = 0.0;
  for (const PileSphere* s : members) ringWidth = std::max(ringWidth, 2.0 * s->radius);
  const auto rings = static_cast<std::size_t>(out.footprintRadius / ringWidth) + 1;
  std::vector<double> top(rings, -INFINITY);
  for (const PileSphere* s : members) {
    const double rho = std::hypot(s->x - out.x0, s->z - out.z0);
    const auto ring = std::min(static_cast<std::size_t>(rho / ringWidth), rings - 1);
    top[ring] = std::max(top[ring], s->y);
  }
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < rings; ++k) {
    const double rho = (static_cast<double>(k) + 0.5) * ringWidth;
    if (top[k] == -INFINITY || rho < 0.15 * out.footprintRadius || rho > 0.85 * out.footprintRadius) continue;
    sw += 1, sx += rho, sy += top[k], sxx += rho * rho, sxy += rho * top[k];
    ++out.fitRings;
  }
  if (out.fitRings >= 3) {
    const double slope = (sw * sxy - sx * sy) / (sw * sxx - sx * sx);
    out.alphaFitDeg = Degrees(std::atan(-slope));
    out.fitSlope = slope;
    out.fitIntercept = (sy - slope * sx) / sw;
    out.fitRhoMin = 0.15 * out.footprintRadius;
    out.fitRhoMax = 0.85 * out.footprintRadius;
  }
  return out;
}

}  // namespace repose
