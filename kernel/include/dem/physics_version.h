#pragma once
/// The version of the kernel's physics. Within one physics version the same scene and seed give
/// the same bits in every build (any thread count, ISA, compiler), so a finished run of a scene is
/// the run any later build of the version would make: the batch commands reuse it instead of
/// running it again. Bump it in the commit that deliberately moves the bits and re-blesses the
/// golden hashes (tests/determinism/test_golden_hash.cpp names the version its hashes belong to).

namespace dem {

inline constexpr int cPhysicsVersion = 1;

}  // namespace dem
