# The repose program. Everything but main() lives in repose_host so that tests can link it.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

file(GLOB DEM_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM DEM_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(repose_host STATIC ${DEM_HOST_SOURCES})
target_include_directories(repose_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(repose_host PUBLIC dem_kernel tomlplusplus::tomlplusplus CLI11::CLI11
                                         nlohmann_json::nlohmann_json Eigen3::Eigen)

add_executable(repose main.cpp)
target_link_libraries(repose PRIVATE repose_host)
