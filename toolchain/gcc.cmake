# Toolchain: GCC (Debian 12 ships g++ 12). Chooses the compiler only; instruction-set flags come
# from DEM_SIMD in the top-level CMakeLists.txt, so this one file builds every SIMD width.
find_program(DEM_GCC_CXX NAMES g++-12 g++ REQUIRED)
find_program(DEM_GCC_CC NAMES gcc-12 gcc)
set(CMAKE_CXX_COMPILER "${DEM_GCC_CXX}")
if(DEM_GCC_CC)
  set(CMAKE_C_COMPILER "${DEM_GCC_CC}")
endif()
