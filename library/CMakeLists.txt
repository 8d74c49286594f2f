# The engine and everything a case can name, as one library; the app and the tests link it.
file(GLOB_RECURSE DPM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dpm STATIC ${DPM_SOURCES})
target_include_directories(dpm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dpm PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(dpm
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp pugixml::pugixml muparser::muparser
          VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry ${HDF5_C_LIBRARIES}
          MPI::MPI_CXX)  # parallel/mpi_communicator.cpp only; no other file includes mpi.h
# The HDF5 C API, for the 'hdf5' output (io/hdf5_*.cpp); FindHDF5 gives variables, not always a target.
target_include_directories(dpm PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(dpm PRIVATE ${HDF5_C_DEFINITIONS})
# MPI's C API only: Open MPI's deprecated C++ bindings do not compile cleanly with -Wextra.
target_compile_definitions(dpm PRIVATE OMPI_SKIP_MPICXX=1)

# The version and git revision, for checkpoints, summary.json and benchmark logs (fixed at configure time).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE DPM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DPM_GIT_REVISION)
  set(DPM_GIT_REVISION "unknown")
endif()
# Only on the files that print them: a definition on the whole target made every reconfigure (a new commit, a
# new test file) recompile the library, the app and the tests.
set_source_files_properties(core/version.cpp engine/checkpoint.cpp engine/run_summary.cpp io/hdf5_output.cpp PROPERTIES
                            COMPILE_DEFINITIONS "DPM_VERSION=\"${PROJECT_VERSION}\";DPM_GIT_REVISION=\"${DPM_GIT_REVISION}\"")
