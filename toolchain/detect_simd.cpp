// Configure-time probe: prints the widest kernel ISA this machine runs (see DEM_SIMD=NATIVE).
#include <cstdio>

int main() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
    std::puts("AVX512");
  else if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    std::puts("AVX2");
  else
    std::puts("SCALAR");
  return 0;
}
