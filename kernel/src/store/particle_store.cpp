#include "store/particle_store.h"

#include <cstring>
#include <initializer_list>

namespace dem {

namespace {

template <class T>
void Register(ParticleStore& store, T* data) {
  if (store.permuted != nullptr) store.permuted[store.permutedCount] = {data, sizeof(T)};
  ++store.permutedCount;
}

template <class T>
T* PerSphere(Arena& arena, ParticleStore& store) {
  T* data = arena.Allocate<T>(store.capacity);
  Register(store, data);
  return data;
}

}  // namespace

void LayoutParticleStore(Arena& arena, std::int64_t spheres, int walls, bool rolling,
                         bool recordContacts, bool clumps, ParticleStore& outStore, bool bodyLevers) {
  ParticleStore& s = outStore;
  s = ParticleStore{};
  s.capacity = PadToLanes(spheres);
  s.wallCount = walls;
  const int wallArrays = walls * (recordContacts ? 6 : 3);
  // 22 + rollSum + material + id + owner + component + 3 offsets from the centre of mass
  const int maxPermuted = 30 + wallArrays;
  s.permuted = arena.Allocate<PermutedArray>(maxPermuted);

  for (double** field : {&s.posX, &s.posY, &s.posZ, &s.velX, &s.velY, &s.velZ, &s.angX, &s.angY,
                         &s.angZ, &s.forceX, &s.forceY, &s.forceZ, &s.torqueX, &s.torqueY,
                         &s.torqueZ, &s.radius, &s.mass, &s.invMass, &s.invInertia, &s.refX,
                         &s.refY, &s.refZ}) {
    *field = PerSphere<double>(arena, s);
  }
  if (rolling) s.rollSum = PerSphere<double>(arena, s);
  s.material = PerSphere<std::int32_t>(arena, s);
  s.id = PerSphere<std::int32_t>(arena, s);
  s.slotOf = arena.Allocate<std::int32_t>(s.capacity);
  s.placeRows = arena.Allocate<double>(4 * s.capacity);
  s.motionRows = arena.Allocate<double>(8 * s.capacity);
  if (clumps) {
    s.owner = PerSphere<std::int32_t>(arena, s);
    s.component = PerSphere<std::int32_t>(arena, s);
  }
  if (bodyLevers) {
    s.comOffX = PerSphere<double>(arena, s);
    s.comOffY = PerSphere<double>(arena, s);
    s.comOffZ = PerSphere<double>(arena, s);
  }

  auto perWall = [&](double**& table) {
    table = arena.Allocate<double*>(walls);
    for (int w = 0; w < walls; ++w) {
      double* data = PerSphere<double>(arena, s);
      if (table != nullptr) table[w] = data;
    }
  };
  perWall(s.wallHistX);
  perWall(s.wallHistY);
  perWall(s.wallHistZ);
  if (recordContacts) {
    perWall(s.wallOverlap);
    perWall(s.wallNormalForce);
    perWall(s.wallTangentialForce);
  }
  DEM_ASSERT(s.permutedCount <= maxPermuted);
  s.count = spheres;
}

bool SpheresAlike(const ParticleStore& store) {
  const ParticleStore& s = store;
  for (std::int64_t i = 1; i < s.count; ++i)
    if (s.radius[i] != s.radius[0] || s.mass[i] != s.mass[0] || s.invMass[i] != s.invMass[0] ||
        s.material[i] != s.material[0])
      return false;
  return s.count > 0;
}

void PermuteParticleStore(ParticleStore& ioStore, const std::int32_t* order, void* scratch) {
  PermuteParticleArrays(ioStore, order, scratch, 0, 1);
  IndexSlotsById(ioStore);
}

void PermuteParticleArrays(ParticleStore& ioStore, const std::int32_t* order, void* scratch, int part, int parts) {
  const std::int64_t n = ioStore.count;
  for (int a = part; a < ioStore.permutedCount; a += parts) {
    const PermutedArray& array = ioStore.permuted[a];
    if (array.elementBytes == 8) {
      auto* data = static_cast<std::uint64_t*>(array.data);
      auto* tmp = static_cast<std::uint64_t*>(scratch);
      for (std::int64_t k = 0; k < n; ++k) tmp[k] = data[order[k]];
      std::memcpy(data, tmp, static_cast<std::size_t>(n) * 8);
    } else {
      DEM_ASSERT(array.elementBytes == 4);
      auto* data = static_cast<std::uint32_t*>(array.data);
      auto* tmp = static_cast<std::uint32_t*>(scratch);
      for (std::int64_t k = 0; k < n; ++k) tmp[k] = data[order[k]];
      std::memcpy(data, tmp, static_cast<std::size_t>(n) * 4);
    }
  }
}

void IndexSlotsById(ParticleStore& ioStore) {
  for (std::int64_t k = 0; k < ioStore.count; ++k) ioStore.slotOf[ioStore.id[k]] = static_cast<std::int32_t>(k);
}

}  // namespace dem
