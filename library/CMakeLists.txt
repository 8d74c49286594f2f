# The engine and everything a case can name, as one library; the app and the tests link it.
file(GLOB_RECURSE DPM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dpm STATIC ${DPM_SOURCES})
target_include_directories(dpm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dpm PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(dpm
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp pugixml::pugixml muparser::muparser
          VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry)
