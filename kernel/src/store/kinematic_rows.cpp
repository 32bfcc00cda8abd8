#include "store/kinematic_rows.h"

namespace dem {

void PackKinematicRows(ParticleStore& ioStore, std::int64_t begin, std::int64_t end) {
  std::int64_t i = begin;
  for (; i + cLanes <= end; i += cLanes) PackRowsAt<DoubleW>(ioStore, i);
  for (; i < end; ++i) PackRowsAt<double>(ioStore, i);
}

void UnpackKinematicRows(ParticleStore& ioStore, std::int64_t begin, std::int64_t end) {
  ParticleStore& s = ioStore;
  for (std::int64_t i = begin; i < end; ++i) {
    const double *const place = s.placeRows + cPlaceRow * i, *const motion = s.motionRows + cMotionRow * i;
    s.posX[i] = place[0], s.posY[i] = place[1], s.posZ[i] = place[2];
    s.velX[i] = motion[0], s.velY[i] = motion[1], s.velZ[i] = motion[2];
    s.angX[i] = motion[4], s.angY[i] = motion[5], s.angZ[i] = motion[6];
  }
}

}  // namespace dem
