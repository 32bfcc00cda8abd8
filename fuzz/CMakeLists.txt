# Coverage-guided fuzz targets (libFuzzer, Clang only): the sphere-sphere pair pass, the cell list,
# the scene parser, the stability guards and the checkpoint reader. See README.md for running them longer and handling a crash.
#
# With DEM_BUILD_FUZZ every target of the build (kernel, host, fuzz) is compiled with coverage
# instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer, so libFuzzer is guided by
# the branches of the code under test, not only by those of the harness; only the fuzz
# executables link libFuzzer's main(). Other programs of such a build (repose, and the tests in
# the `asan` preset, which builds them and the fuzz targets together) still link and run, sanitized.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DEM_BUILD_FUZZ needs Clang's libFuzzer (configure with toolchain/clang.cmake, "
                      "e.g. `cmake --preset fuzz`); the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()

# Instruments everything that links dem_options (so, transitively, everything of the project).
target_compile_options(dem_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(dem_options INTERFACE -fsanitize=address,undefined)

# Seconds each ctest run fuzzes a target (the CI budget); run longer by hand (README.md).
set(DEM_FUZZ_SECONDS 20 CACHE STRING "Seconds of fuzzing per target in each ctest run")

# ctest runs each target from a fresh copy of its seed corpus in the build tree, so the corpus in
# the repository only changes when someone merges new inputs into it on purpose.
function(dem_add_fuzzer name max_len)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # Coverage of the harness itself only slows the search (harness_coverage.ignorelist).
  target_compile_options(${name} PRIVATE
                         -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/harness_coverage.ignorelist)
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  set(extra -max_len=${max_len})
  if(EXISTS ${dict})
    list(APPEND extra -dict=${dict})
  endif()
  string(REPLACE ";" "\\;" extra "${extra}")
  add_test(NAME fuzz:${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}>
                   -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run/${name} -DSECONDS=${DEM_FUZZ_SECONDS}
                   "-DEXTRA=${extra}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz:${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

dem_add_fuzzer(fuzz_contact 1024 dem_kernel_internal)
dem_add_fuzzer(fuzz_cell_list 4096 dem_kernel_internal)
if(TARGET repose_host)
  dem_add_fuzzer(fuzz_scene 16384 repose_host)
  dem_add_fuzzer(fuzz_guards 256 repose_host)
  dem_add_fuzzer(fuzz_checkpoint 65536 repose_host)
endif()

# ctest looks for tests from the top of the build tree, which enables testing only with
# DEM_BUILD_TESTS; enable it there at the end of configuring (as host/ defers its own hook).
enable_testing()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL enable_testing)
