# One Catch2 executable per folder (unit, property, regression, determinism); every TEST_CASE is
# a ctest test labelled with its folder, so `ctest -L regression` runs one kind.
find_package(Catch2 REQUIRED)
include(Catch)

add_library(dem_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(dem_catch_main PUBLIC Catch2::Catch2 dem_options)

foreach(kind unit property regression determinism)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(dem_${kind}_tests ${sources} $<TARGET_OBJECTS:dem_catch_main>)
  target_include_directories(dem_${kind}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dem_${kind}_tests PRIVATE Catch2::Catch2 dem_kernel_internal)
  if(TARGET repose_host)
    target_link_libraries(dem_${kind}_tests PRIVATE repose_host)
    target_compile_definitions(dem_${kind}_tests PRIVATE DEM_HAVE_HOST=1
                               REPOSE_BINARY="$<TARGET_FILE:repose>")
  endif()
  target_compile_definitions(dem_${kind}_tests PRIVATE
                             DEM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  catch_discover_tests(dem_${kind}_tests TEST_PREFIX "${kind}: " PROPERTIES LABELS ${kind})
endforeach()
