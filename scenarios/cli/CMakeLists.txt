# cli/: the golfdrive command, a thin layer over the tasks. Each cmd_*.cpp
# (and bench/cmd_bench_*.cpp) registers its subcommand itself.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_executable(golfdrive ${sources})
target_link_libraries(golfdrive PRIVATE golfdrive_tasks golfdrive_swing_diagnose CLI11::CLI11)
