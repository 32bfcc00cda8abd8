#include "grid/radix_sort.h"

#include <cstring>
#include <utility>

namespace dem {

void RadixSortPairs(std::uint64_t* keys, std::int32_t* values, std::int64_t n,
                    std::uint64_t* scratchKeys, std::int32_t* scratchValues) {
  constexpr int cPasses = 8;
  std::int64_t histogram[cPasses][256];
  std::memset(histogram, 0, sizeof(histogram));
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint64_t key = keys[k];
    for (int pass = 0; pass < cPasses; ++pass) ++histogram[pass][(key >> (8 * pass)) & 0xff];
  }
  std::uint64_t* srcKeys = keys;
  std::int32_t* srcValues = values;
  std::uint64_t* dstKeys = scratchKeys;
  std::int32_t* dstValues = scratchValues;
  for (int pass = 0; pass < cPasses; ++pass) {
    std::int64_t* counts = histogram[pass];
    const std::uint64_t firstDigit = n > 0 ? (srcKeys[0] >> (8 * pass)) & 0xff : 0;
    if (counts[firstDigit] == n) continue;  // every key has this digit: the pass would not move anything
    std::int64_t offset = 0;
    for (int digit = 0; digit < 256; ++digit) {
      const std::int64_t c = counts[digit];
      counts[digit] = offset;
      offset += c;
    }
    for (std::int64_t k = 0; k < n; ++k) {
      const std::int64_t at = counts[(srcKeys[k] >> (8 * pass)) & 0xff]++;
      dstKeys[at] = srcKeys[k];
      dstValues[at] = srcValues[k];
    }
    std::swap(srcKeys, dstKeys);
    std::swap(srcValues, dstValues);
  }
  if (srcKeys != keys) {
    std::memcpy(keys, srcKeys, static_cast<std::size_t>(n) * sizeof(std::uint64_t));
    std::memcpy(values, srcValues, static_cast<std::size_t>(n) * sizeof(std::int32_t));
  }
}

}  // namespace dem
