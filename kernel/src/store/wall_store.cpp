#include "store/wall_store.h"

#include <cmath>

namespace dem {

void LayoutWallStore(Arena& arena, const SceneDesc& scene, WallStore& outWalls) {
  outWalls.count = static_cast<int>(scene.walls.size());
  outWalls.walls = arena.Allocate<Wall>(outWalls.count);
  outWalls.anyMoving = false;
  if (outWalls.walls == nullptr) return;
  for (int w = 0; w < outWalls.count; ++w) {
    const WallDesc& d = scene.walls[static_cast<std::size_t>(w)];
    Wall& wall = outWalls.walls[w];
    wall = Wall{};
    wall.type = d.type;
    wall.material = d.material;
    const Vec3 p = d.type == EWallType::Plane ? d.point : d.base;
    const Vec3 n = d.type == EWallType::Plane ? d.normal : d.axis;
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    wall.px = p.x, wall.py = p.y, wall.pz = p.z;
    wall.nx = n.x / len, wall.ny = n.y / len, wall.nz = n.z / len;
    wall.radius = d.radius;
    wall.height = d.height;
    wall.moving = d.moving;
    wall.start = d.motion.start;
    wall.mvx = d.motion.velocity.x, wall.mvy = d.motion.velocity.y, wall.mvz = d.motion.velocity.z;
    outWalls.anyMoving = outWalls.anyMoving || d.moving;
  }
  MoveWalls(outWalls, 0.0);
}

void MoveWalls(WallStore& ioWalls, double t) {
  for (int w = 0; w < ioWalls.count; ++w) {
    Wall& wall = ioWalls.walls[w];
    if (!wall.moving) continue;
    const bool started = t >= wall.start;
    const double elapsed = started ? t - wall.start : 0.0;
    wall.ox = wall.mvx * elapsed, wall.oy = wall.mvy * elapsed, wall.oz = wall.mvz * elapsed;
    wall.vx = started ? wall.mvx : 0.0;
    wall.vy = started ? wall.mvy : 0.0;
    wall.vz = started ? wall.mvz : 0.0;
  }
}

}  // namespace dem
