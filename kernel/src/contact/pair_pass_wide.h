#pragma once
/// The wide sphere-sphere pair pass: the pair list in batches of cLanes pairs through the same
/// contact model (contact_model.h instantiated for DoubleW), bitwise equal to the scalar reference
/// ComputePairForcesScalar in DEM_DETERMINISTIC builds, whatever the backend.

#include "contact/contact_pass.h"
#include "contact/pair_results.h"
#include "contact/sphere_sums.h"

namespace dem {

/// Sphere-sphere contact forces of every pair of the list, cLanes pairs at a time; the force,
/// torque and rollSum of each touching pair are added onto its spheres in pair order (the wide
/// counterpart of ComputePairForcesScalar). dt (unit: s).
void ComputePairForcesWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                           double dt, ContactFeatures features);

/// The same pass adding onto the spheres' rows of ioSums (sphere_sums.h) instead of the store's
/// arrays: the rows of every sphere the pairs touch must hold its sums (LoadSphereSums) and go
/// back to the store after (StoreSphereSums). The same bits as ComputePairForcesWide.
void ComputePairForcesWideInRows(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                                 ContactFeatures features, SphereSums& ioSums);

/// The same pass with each in-range pair's results written into row p of outRows instead of
/// added onto its spheres (rows of pairs out of range get touching = 0); histories and recorded
/// diagnostics are written as by ComputePairForcesWide. Double only. See pair_results.h.
void ComputePairResultsWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                            ContactFeatures features, PairRows& outRows);

}  // namespace dem
