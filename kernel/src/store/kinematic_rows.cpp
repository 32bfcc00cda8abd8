#include "store/kinematic_rows.h"

namespace dem {

void PackKinematicRows(ParticleStore& ioStore, std::int64_t begin, std::int64_t end) {
  std::int64_t i = begin;
  for (; i + cLanes <= end; i += cLanes) PackRowsAt<DoubleW>(ioStore, i);
  for (; i < end; ++i) PackRowsAt<double>(ioStore, i);
}

}  // namespace dem
