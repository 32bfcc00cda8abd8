#pragma once
/// Shared pieces of the fuzz targets: a reader that turns the fuzzer's bytes into bounded values,
/// an aligned block for an Arena, and the failure report (print, then abort so libFuzzer saves the
/// input as a crash).
///
/// The reader takes bytes from the front and yields zeros once they run out, so every input
/// decodes to some configuration and a longer input only refines it; mutations near the start
/// change the coarse structure (counts, modes), later bytes the details.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace dem::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : mData(data), mSize(size) {}

  std::uint8_t U8() { return mPos < mSize ? mData[mPos++] : 0; }
  std::uint16_t U16() { return static_cast<std::uint16_t>(U8() | U8() << 8); }
  std::int8_t S8() { return static_cast<std::int8_t>(U8()); }
  bool Bit() { return (U8() & 1u) != 0; }

  /// In [0, 1], 256 steps, both ends reachable.
  double Unit8() { return U8() / 255.0; }
  /// In [0, 1], 65536 steps, both ends reachable.
  double Unit16() { return U16() / 65535.0; }
  /// In [-1, 1], both ends and exact zero reachable.
  double Signed8() { return Clamp(S8() / 127.0, -1.0, 1.0); }
  /// In [lo, hi], evenly in the logarithm (lo, hi > 0).
  double Log8(double lo, double hi) { return lo * std::pow(hi / lo, Unit8()); }
  double Log16(double lo, double hi) { return lo * std::pow(hi / lo, Unit16()); }
  /// In [0, n) (n > 0).
  int Below(int n) { return U8() % n; }

  std::size_t Consumed() const { return mPos; }

 private:
  static double Clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
  const std::uint8_t* mData;
  std::size_t mSize;
  std::size_t mPos = 0;
};

/// A zero-filled, 64-byte aligned block of `bytes` bytes for a carving Arena.
class AlignedBlock {
 public:
  explicit AlignedBlock(std::size_t bytes) : mBytes(bytes + 64, std::byte{0}) {}
  void* Data() {
    const auto misalign = reinterpret_cast<std::uintptr_t>(mBytes.data()) % 64;
    return mBytes.data() + (64 - misalign) % 64;
  }
  std::size_t Size() const { return mBytes.size() - 64; }

 private:
  std::vector<std::byte> mBytes;
};

/// Reports a broken property and aborts: libFuzzer writes the input to crash-<sha1>.
[[noreturn]] inline void Fail(const char* target, const char* what) {
  std::fprintf(stderr, "%s: property violated: %s\n", target, what);
  std::abort();
}

}  // namespace dem::fuzz

/// Checks a property of the decoded case; on failure prints the condition, the line and a detail.
#define FUZZ_CHECK(target, cond, ...)                                             \
  do {                                                                            \
    if (!(cond)) {                                                                \
      std::fprintf(stderr, "%s:%d: %s\n  ", __FILE__, __LINE__, #cond);           \
      std::fprintf(stderr, __VA_ARGS__);                                          \
      std::fprintf(stderr, "\n");                                                 \
      ::dem::fuzz::Fail(target, #cond);                                           \
    }                                                                             \
  } while (0)
