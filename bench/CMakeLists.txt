# Google Benchmark programs; results are committed under bench/results/<cpu>_<isa>/.
find_package(benchmark REQUIRED)
file(GLOB DEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${DEM_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE benchmark::benchmark dem_kernel_internal)
endforeach()
# bench_step also times the host's watchdog against the step it guards (BM_Step_Watchdog).
if(TARGET repose_host)
  target_link_libraries(bench_step PRIVATE repose_host)
  target_compile_definitions(bench_step PRIVATE DEM_BENCH_HOST=1)
endif()

# What the two cores pay to hand data to each other (docs/performance.md): no kernel, two pinned threads.
find_package(Threads REQUIRED)
add_executable(core_handoff limits/core_handoff.cpp)
target_link_libraries(core_handoff PRIVATE Threads::Threads)

# The stability map (docs/stability.md): impacts over G, e, speed and step, with the host's guards
# run on each, so it links the host library rather than the kernel's internals.
if(TARGET repose_host)
  add_executable(stability_map stability/stability_map.cpp stability/stability_impact.cpp
                               stability/stability_heat_map.cpp)
  target_link_libraries(stability_map PRIVATE dem_kernel repose_host)
endif()

# The coverage of `repose calibrate`'s intervals on synthetic responses
# (docs/results/calibration/coverage.md): the real search, no DEM.
if(TARGET repose_host)
  add_executable(calibration_coverage coverage/calibration_coverage.cpp)
  target_link_libraries(calibration_coverage PRIVATE repose_host)
  add_executable(joint_coverage coverage/joint_coverage.cpp)
  target_link_libraries(joint_coverage PRIVATE repose_host)
endif()
