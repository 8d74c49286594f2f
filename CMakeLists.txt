cmake_minimum_required(VERSION 3.25)
project(dpmapp VERSION 0.1.0 LANGUAGES C CXX)

# The release build is the default: DEM runs are long and a debug build is 10x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DPM_BUILD_TESTS "Build the unit and integration tests" ON)
option(DPM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang; CMake preset 'fuzz')" OFF)

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(pugixml REQUIRED)
find_package(muparser REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOGeometry)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

add_subdirectory(library)
add_subdirectory(app)

if(DPM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(DPM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
