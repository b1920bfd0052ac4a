# diagnose/: measured shots -> what the ball-flight (or impact) model gets
# wrong -> the cause from a catalog of extensions -> the fitted gain.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(golfdrive_diagnose STATIC ${sources})
target_link_libraries(golfdrive_diagnose PUBLIC golfdrive_io golfdrive_ballflight golfdrive_impact golfdrive_optim)
