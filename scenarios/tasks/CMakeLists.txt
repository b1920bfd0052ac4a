# tasks/: what a scenario asks for, run and written: simulate, flight,
# impact, shaft, optimize (and its continuation), sweep, noise, reference.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(golfdrive_tasks STATIC ${sources})
target_link_libraries(golfdrive_tasks PUBLIC golfdrive_replay golfdrive_diagnose golfdrive_io golfdrive_config golfdrive_drive)
