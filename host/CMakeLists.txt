# The repose program. Everything but main() lives in repose_host so that tests can link it.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's distributions (stats/)

# Embed a text file in the program as `inline constexpr std::string_view NAME` in
# generated/HEADER: the file in the repository stays the one source of truth, and editing it
# re-runs this configure step.
function(repose_embed_text source name header)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${source})
  file(READ ${PROJECT_SOURCE_DIR}/${source} EMBED_TEXT)
  if(EMBED_TEXT MATCHES "\\)repose_embedded\"")
    message(FATAL_ERROR "${source} contains the raw-string delimiter )repose_embedded\"")
  endif()
  set(EMBED_SOURCE ${source})
  set(EMBED_NAME ${name})
  configure_file(embedded_text.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/${header} @ONLY)
endfunction()
# The paper's scene (repose scene, repose run) and its Table 3 (repose sweep compares against it).
repose_embed_text(host/scenes/paper_repose.toml cPaperReposeToml paper_repose_toml.h)
repose_embed_text(tests/data/paper_table3.csv cPaperTable3Csv paper_table3_csv.h)

# One folder a room, by floors; a room includes only the rooms below it: common/ (errors, signals,
# text, files, exit codes) and stats/ (distributions and intervals); scene/ (the scene file);
# repose/ (the test's fill, protocol and angle) and batch/ (many runs as child processes);
# report/ (what a run writes) and pile/ (`repose pile`); run/ (one run); sweep/, fidelity/ and
# calibrate/ (the batch commands); main.cpp on top. Includes name the room.
file(GLOB_RECURSE DEM_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM DEM_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(repose_host STATIC ${DEM_HOST_SOURCES})
target_include_directories(repose_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                       PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(repose_host PRIVATE REPOSE_VERSION="${PROJECT_VERSION}")
target_link_libraries(repose_host PUBLIC dem_kernel tomlplusplus::tomlplusplus CLI11::CLI11
                                         nlohmann_json::nlohmann_json Eigen3::Eigen Boost::headers)

add_executable(repose main.cpp)
target_link_libraries(repose PRIVATE repose_host)

# The unit tests run the repose binary (REPOSE_BINARY), so building them must build it too. The test
# targets are made after this directory, hence the deferred call at the end of the top level.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _repose_tests_need_binary)
function(_repose_tests_need_binary)
  if(TARGET dem_unit_tests)
    add_dependencies(dem_unit_tests repose)
  endif()
endfunction()
