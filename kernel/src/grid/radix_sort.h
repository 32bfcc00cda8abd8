#pragma once
/// Stable LSD radix sort of 64-bit keys with 32-bit payloads, 8 bits a pass; passes whose digit is
/// the same for every key are skipped, so small key ranges cost few passes. No allocation: the
/// caller passes scratch of the same length.

#include <cstdint>

namespace dem {

/// Sorts keys[0..n) ascending, carrying values along; ties keep their input order.
void RadixSortPairs(std::uint64_t* keys, std::int32_t* values, std::int64_t n,
                    std::uint64_t* scratchKeys, std::int32_t* scratchValues);

}  // namespace dem
