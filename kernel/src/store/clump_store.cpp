#include "store/clump_store.h"

#include <cstring>
#include <initializer_list>

namespace dem {

namespace {

/// Calls f(array) for every per-body array that the bodies' order permutes (all but slotOf and
/// the sums of ForEachBodySum), in one fixed order, so layout and permutation list the same arrays.
template <class F>
void ForEachBodyArray(ClumpStore& c, F&& f) {
  for (double** field :
       {&c.posX, &c.posY, &c.posZ, &c.velX, &c.velY, &c.velZ, &c.qW, &c.qX, &c.qY, &c.qZ, &c.momX, &c.momY,
        &c.momZ, &c.angX, &c.angY, &c.angZ}) {
    f(*field);
  }
  f(c.firstSphere), f(c.sphereCount), f(c.templateOf), f(c.id);
}

/// The step's sums, which GatherClumpForces rewrites for every body after each re-sort and before
/// anything reads them: laid out, never permuted.
template <class F>
void ForEachBodySum(ClumpStore& c, F&& f) {
  for (double** field : {&c.forceX, &c.forceY, &c.forceZ, &c.torqueX, &c.torqueY, &c.torqueZ, &c.rollSum}) f(*field);
}

}  // namespace

void LayoutClumpStore(Arena& arena, std::int64_t bodies, std::int64_t templates, std::int64_t templateSpheres,
                      ClumpStore& outStore) {
  ClumpStore& c = outStore;
  c = ClumpStore{};
  c.count = bodies;
  const auto carve = [&]<class T>(T*& array) { array = arena.Allocate<T>(PadToLanes(bodies)); };
  ForEachBodyArray(c, carve);
  ForEachBodySum(c, carve);
  c.slotOf = arena.Allocate<std::int32_t>(PadToLanes(bodies));
  c.poseRows = arena.Allocate<double>(cPoseRow * PadToLanes(bodies));
  ClumpTemplateTable& t = c.templates;
  t.count = templates, t.sphereCount = templateSpheres;
  t.inverseRows = arena.Allocate<double>(cTemplateRow * templates);
  for (double** field : {&t.mass, &t.frameW, &t.frameX, &t.frameY, &t.frameZ, &t.boundRadius})
    *field = arena.Allocate<double>(templates);
  t.sphereRows = arena.Allocate<double>(cTemplateRow * templateSpheres);
}

void OrderBodiesBySpheres(const ClumpStore& bodies, const ParticleStore& spheres, const std::int32_t* sphereOrder,
                          const std::int64_t* sphereBlock, int blocks, std::int32_t* outOrder,
                          std::int64_t* outBodyBlock) {
  std::int64_t placed = 0;
  int block = 1;
  outBodyBlock[0] = 0;
  for (std::int64_t k = 0; k < spheres.count; ++k) {
    while (block < blocks && sphereBlock[block] <= k) outBodyBlock[block++] = placed;
    const std::int32_t old = sphereOrder[k], body = spheres.owner[old];
    if (spheres.id[old] == bodies.firstSphere[body]) outOrder[placed++] = body;
  }
  while (block <= blocks) outBodyBlock[block++] = placed;
  DEM_ASSERT(placed == bodies.count);
}

void PermuteClumpArrays(ClumpStore& ioBodies, const std::int32_t* order, void* scratch, int part, int parts) {
  const std::int64_t n = ioBodies.count;
  int index = 0;
  ForEachBodyArray(ioBodies, [&]<class T>(T*& array) {
    if (index++ % parts != part) return;
    T* tmp = static_cast<T*>(scratch);
    for (std::int64_t k = 0; k < n; ++k) tmp[k] = array[order[k]];
    std::memcpy(array, tmp, static_cast<std::size_t>(n) * sizeof(T));
  });
}

void IndexBodySlotsById(ClumpStore& ioBodies) {
  for (std::int64_t k = 0; k < ioBodies.count; ++k) ioBodies.slotOf[ioBodies.id[k]] = static_cast<std::int32_t>(k);
}

void RelabelOwners(ParticleStore& ioSpheres, const std::int32_t* map) {
  for (std::int64_t i = 0; i < ioSpheres.count; ++i) ioSpheres.owner[i] = map[ioSpheres.owner[i]];
}

}  // namespace dem
