# The DEM kernel: a static library with a small public interface (include/dem) and its
# internals (src/, by layer: core, memory, store, grid, contact, step).
file(GLOB_RECURSE DEM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dem_kernel STATIC ${DEM_KERNEL_SOURCES})
target_include_directories(dem_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Eigen serves the per-body rigid-body maths at setup (clump mass properties); its fixed-size
# types never allocate, and nothing of it runs in the per-lane loops.
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(dem_kernel PUBLIC dem_options PRIVATE Eigen3::Eigen)
# Tests and benchmarks may reach the internals (pair kernels, cell list) directly.
add_library(dem_kernel_internal INTERFACE)
target_include_directories(dem_kernel_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dem_kernel_internal INTERFACE dem_kernel)
