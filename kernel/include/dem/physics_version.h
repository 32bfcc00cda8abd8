#pragma once
/// The version of the kernel's physics. Within one physics version the same scene and seed give
/// the same bits in every build (any thread count, ISA, compiler), so a finished run of a scene is
/// the run any later build of the version would make: the batch commands reuse it instead of
/// running it again. Bump it in the commit that deliberately moves the bits and re-blesses the
/// golden hashes (tests/determinism/test_golden_hash.cpp names the version its hashes belong to).

namespace dem {

/// Version 2: a clump scene's re-sort keeps each body's spheres in consecutive slots (the pairs'
/// order, so every sum's, changes), and the clump kick's rolling friction is one division.
inline constexpr int cPhysicsVersion = 2;

}  // namespace dem
