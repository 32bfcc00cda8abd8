# One Catch2 executable per folder (unit, property, regression, determinism); every TEST_CASE is
# a ctest test labelled with its folder, so `ctest -L regression` runs one kind.
find_package(Catch2 REQUIRED)
include(Catch)

add_library(dem_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(dem_catch_main PUBLIC Catch2::Catch2 dem_options)

# Tests tagged [rig] run whole repose runs on a small rig through the binary (calibrations,
# checkpoints): seconds each in a release build, many minutes under the sanitizers' -O1, where the
# code they drive is covered by its own tests instead (the synthetic search, the state image, the
# checkpoint fuzzer). The sanitizer build leaves them out, and the [heavy] tests too: property and
# regression tests of a few seconds in release that take two minutes each under the sanitizers'
# -O1 with the fuzzers' coverage (the asan preset builds both), whose code other tests drive under
# the sanitizers (the wide pass's tail lengths and fuzz_contact; the clump tests of tests/unit and
# the golden clump hash).
if(DEM_SANITIZE)
  set(DEM_TEST_SPEC "~[rig]~[heavy]")
else()
  set(DEM_TEST_SPEC "*")
endif()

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
  catch_discover_tests(dem_${kind}_tests TEST_PREFIX "${kind}: " PROPERTIES LABELS ${kind} TEST_SPEC ${DEM_TEST_SPEC})
endforeach()
