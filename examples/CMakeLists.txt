# Programs built against an installed dem kernel, as another project would build them:
#   cmake --install build/release --prefix /tmp/dem
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=/tmp/dem && cmake --build build/examples
cmake_minimum_required(VERSION 3.22)
project(dem_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(dem CONFIG REQUIRED)
message(STATUS "dem kernel found: ISA ${DEM_ISA}, deterministic ${DEM_DETERMINISTIC}")

add_executable(drop_spheres drop/drop_spheres.cpp)
target_link_libraries(drop_spheres PRIVATE dem::kernel)
