#pragma once
/// Walls: infinite planes and finite open tubes, each with a material and a prescribed
/// translation. A tube is a shell of zero thickness: a sphere touches its nearest point, which is
/// on the inner or outer surface or on one of the two rim circles, so one closest-point query
/// covers surface and edge contacts with a normal that turns smoothly between them.

#include <cstdint>

#include "dem/scene_desc.h"
#include "memory/arena.h"

namespace dem {

struct Wall {
  EWallType type = EWallType::Plane;
  std::int32_t material = -1;
  double px = 0, py = 0, pz = 0;  ///< plane point or tube base at t = 0 (unit: m)
  double nx = 0, ny = 1, nz = 0;  ///< plane normal or tube axis (unit vector)
  double radius = 0, height = 0;  ///< tube only (unit: m)
  bool moving = false;
  double start = 0;                        ///< motion start (unit: s)
  double mvx = 0, mvy = 0, mvz = 0;        ///< motion velocity once started (unit: m/s)
  double ox = 0, oy = 0, oz = 0;           ///< current displacement (unit: m)
  double vx = 0, vy = 0, vz = 0;           ///< current velocity (unit: m/s)
};

struct WallStore {
  int count = 0;
  bool anyMoving = false;
  Wall* walls = nullptr;
};

void LayoutWallStore(Arena& arena, const SceneDesc& scene, WallStore& outWalls);

/// Sets each moving wall's displacement and velocity for time t.
void MoveWalls(WallStore& ioWalls, double t);

}  // namespace dem
