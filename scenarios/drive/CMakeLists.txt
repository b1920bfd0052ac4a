# drive/: the drive that joins the modules (golfer + club -> impact ->
# flight), its parts, the swing cost and the schedule space. Knows no file
# format.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(golfdrive_drive STATIC ${sources})
target_link_libraries(golfdrive_drive PUBLIC
  golfdrive_golfer golfdrive_shaft golfdrive_impact golfdrive_ballflight golfdrive_optim golfdrive_core)
