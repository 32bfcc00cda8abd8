#pragma once
/// Structure-of-arrays store of the spheres: one aligned array per quantity, carved from the
/// arena once. Index i is a storage slot that changes when the store is re-sorted by cell;
/// id[i] is the sphere's stable id (its body id) and slotOf[id] finds it again.
///
/// Per-sphere state that must follow a sphere through a re-sort (its wall-contact history, say)
/// lives here too and is registered in `permuted`, so one pass moves everything consistently.

#include <cstdint>

#include "core/base.h"
#include "memory/arena.h"

namespace dem {

/// One array that a re-sort must permute.
struct PermutedArray {
  void* data = nullptr;
  std::int32_t elementBytes = 0;
};

struct ParticleStore {
  std::int64_t count = 0;     ///< live spheres
  std::int64_t capacity = 0;  ///< padded to cLanePadding

  double* posX = nullptr;  ///< centre (unit: m)
  double* posY = nullptr;
  double* posZ = nullptr;
  double* velX = nullptr;  ///< (unit: m/s)
  double* velY = nullptr;
  double* velZ = nullptr;
  double* angX = nullptr;  ///< angular velocity, world frame (unit: rad/s)
  double* angY = nullptr;
  double* angZ = nullptr;
  double* forceX = nullptr;  ///< total force of the last evaluation (unit: N)
  double* forceY = nullptr;
  double* forceZ = nullptr;
  double* torqueX = nullptr;  ///< total contact torque about the centre (unit: N m)
  double* torqueY = nullptr;
  double* torqueZ = nullptr;
  double* rollSum = nullptr;  ///< sum of mu_r |F_n| R_i over contacts (unit: N m); rolling scenes only
  double* radius = nullptr;     ///< (unit: m)
  double* mass = nullptr;       ///< (unit: kg)
  double* invMass = nullptr;    ///< (unit: 1/kg)
  double* invInertia = nullptr; ///< 1 / (2/5 m R^2) (unit: 1/(kg m^2))
  double* refX = nullptr;  ///< position at the last neighbour-list build (unit: m)
  double* refY = nullptr;
  double* refZ = nullptr;
  std::int32_t* material = nullptr;
  std::int32_t* id = nullptr;
  std::int32_t* slotOf = nullptr;  ///< by stable id: current slot (not permuted itself)

  /// Clump scenes only: the owning body (its slot) and the sphere's component, its row in the
  /// template table (ClumpTemplateTable::sphereRows: its centre in the body's principal frame).
  std::int32_t* owner = nullptr;
  std::int32_t* component = nullptr;
  /// Body-lever rolling scenes only: sphere centre minus its body's centre of mass, world frame,
  /// as the last sphere placement left it (unit: m).
  double* comOffX = nullptr;
  double* comOffY = nullptr;
  double* comOffZ = nullptr;

  /// Tangential history of each sphere's contact with each wall, [wall][sphere] (unit: m).
  int wallCount = 0;
  double** wallHistX = nullptr;
  double** wallHistY = nullptr;
  double** wallHistZ = nullptr;

  /// Last wall-contact diagnostics, [wall][sphere]; only when contacts are recorded.
  double** wallOverlap = nullptr;
  double** wallNormalForce = nullptr;
  double** wallTangentialForce = nullptr;

  /// Each sphere's kinematics in rows (kinematic_rows.h), so that a pass loads a lane's values
  /// from one or two lines instead of gathering them from three to six arrays: placeRows x, y, z,
  /// R (four per slot), motionRows v x, y, z, 0, omega x, y, z, 0 (eight per slot). Not permuted
  /// (packed again after a re-sort); within a call of a double-law scene they are ahead of the
  /// position, velocity and spin arrays, which are unpacked from them at a rebuild and for the
  /// call's end.
  double* placeRows = nullptr;
  double* motionRows = nullptr;

  PermutedArray* permuted = nullptr;
  int permutedCount = 0;
};

/// Carves the store for `spheres` spheres and `walls` walls; `rolling` adds rollSum,
/// `recordContacts` the diagnostic arrays, `clumps` the owner and component and `bodyLevers` the
/// offsets from the centre of mass (absent features take no memory).
void LayoutParticleStore(Arena& arena, std::int64_t spheres, int walls, bool rolling,
                         bool recordContacts, bool clumps, ParticleStore& outStore, bool bodyLevers = false);

/// Whether the live spheres share one radius, mass, inverse mass and material (a scene of one
/// kind of grain): then every contact's R*, m* and material pair are those of sphere 0.
bool SpheresAlike(const ParticleStore& store);

/// Reorders every registered array so that new slot k holds old slot order[k]; scratch holds at
/// least capacity * 8 bytes. Updates slotOf.
void PermuteParticleStore(ParticleStore& ioStore, const std::int32_t* order, void* scratch);

/// The same in parts that may run at the same time, each with its own scratch: part p of
/// `parts` reorders the registered arrays p, p + parts, ...; then IndexSlotsById once.
void PermuteParticleArrays(ParticleStore& ioStore, const std::int32_t* order, void* scratch, int part, int parts);
/// slotOf[id[k]] = k for every live slot k.
void IndexSlotsById(ParticleStore& ioStore);

}  // namespace dem
