#include "store/clump_store.h"

#include <initializer_list>

namespace dem {

void LayoutClumpStore(Arena& arena, std::int64_t bodies, ClumpStore& outStore) {
  ClumpStore& c = outStore;
  c = ClumpStore{};
  c.count = bodies;
  for (double** field :
       {&c.posX, &c.posY, &c.posZ, &c.velX, &c.velY, &c.velZ, &c.qW, &c.qX, &c.qY, &c.qZ, &c.momX, &c.momY,
        &c.momZ, &c.angX, &c.angY, &c.angZ, &c.forceX, &c.forceY, &c.forceZ, &c.torqueX, &c.torqueY,
        &c.torqueZ, &c.rollSum, &c.mass, &c.invMass, &c.invIx, &c.invIy, &c.invIz, &c.frameW, &c.frameX,
        &c.frameY, &c.frameZ, &c.boundRadius}) {
    *field = arena.Allocate<double>(PadToLanes(bodies));
  }
  for (double*& entry : c.rot) entry = arena.Allocate<double>(PadToLanes(bodies));
  c.firstSphere = arena.Allocate<std::int32_t>(PadToLanes(bodies));
  c.sphereCount = arena.Allocate<std::int32_t>(PadToLanes(bodies));
}

}  // namespace dem
