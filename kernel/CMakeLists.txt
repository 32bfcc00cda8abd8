# The DEM kernel: a static library with a small public interface (include/dem) and its
# internals (src/, by layer: core, memory, store, grid, contact, step).
file(GLOB_RECURSE DEM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dem_kernel STATIC ${DEM_KERNEL_SOURCES})
add_library(dem::kernel ALIAS dem_kernel)
set_target_properties(dem_kernel PROPERTIES EXPORT_NAME kernel OUTPUT_NAME dem_kernel)
target_include_directories(dem_kernel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Eigen serves the per-body rigid-body maths at setup (clump mass properties); its fixed-size
# types never allocate, and nothing of it runs in the per-lane loops. It is header-only and
# private, so the installed package does not depend on it.
find_package(Eigen3 REQUIRED NO_MODULE)
# In this build tree the kernel carries the project's flags to whatever links it (warnings,
# sanitizers, the ISA); an installed kernel carries only what its users must share with it: the
# ISA and determinism definitions and flags (dem_isa below).
target_link_libraries(dem_kernel PUBLIC $<BUILD_INTERFACE:dem_options> PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
target_compile_definitions(dem_kernel INTERFACE $<INSTALL_INTERFACE:${DEM_ISA_DEFINITIONS}>)
target_compile_options(dem_kernel INTERFACE $<INSTALL_INTERFACE:${DEM_ISA_FLAGS}>)

# cmake --install: the static library, the public headers and a CMake package, so that another
# project can `find_package(dem CONFIG REQUIRED)` and link `dem::kernel` (examples/ does).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS dem_kernel EXPORT demTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/dem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT demTargets NAMESPACE dem:: FILE demTargets.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dem)
configure_package_config_file(demConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/demConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dem)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/demConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/demConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/demConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dem)
# Tests and benchmarks may reach the internals (pair kernels, cell list) directly.
add_library(dem_kernel_internal INTERFACE)
target_include_directories(dem_kernel_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dem_kernel_internal INTERFACE dem_kernel)
