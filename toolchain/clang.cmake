# Toolchain: Clang (Debian 12 ships clang++ 14, with GCC 12's libstdc++). Chooses the compiler
# only; instruction-set flags come from DEM_SIMD in the top-level CMakeLists.txt, so this one file
# builds every SIMD width.
find_program(DEM_CLANG_CXX NAMES clang++-14 clang++ REQUIRED)
find_program(DEM_CLANG_CC NAMES clang-14 clang)
set(CMAKE_CXX_COMPILER "${DEM_CLANG_CXX}")
if(DEM_CLANG_CC)
  set(CMAKE_C_COMPILER "${DEM_CLANG_CC}")
endif()
