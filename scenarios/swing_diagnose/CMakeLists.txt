# swing_diagnose/: measured swing kinematics -> what the golfer model gets
# wrong per joint and phase -> the cause from a catalog of golfer-model
# extensions -> the fitted gain in the kinematics and the drive.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(golfdrive_swing_diagnose STATIC ${sources})
target_link_libraries(golfdrive_swing_diagnose PUBLIC golfdrive_io golfdrive_drive golfdrive_optim)
