add_executable(dpmapp main.cpp commands.cpp run_commands.cpp)
target_compile_options(dpmapp PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(dpmapp PRIVATE dpm MPI::MPI_CXX CLI11::CLI11 fmt::fmt)
