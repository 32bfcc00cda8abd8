# Google Benchmark programs; results are committed under bench/results/<cpu>_<isa>/.
find_package(benchmark REQUIRED)
file(GLOB DEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${DEM_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE benchmark::benchmark dem_kernel_internal)
endforeach()
