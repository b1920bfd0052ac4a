# scenarios: YAML scenarios, measured-data I/O, the tasks that join the
# modules, and the golfdrive command line (cli/). New task sources
# (scenarios/*.cpp) and commands (cli/cmd_*.cpp, which register themselves)
# are picked up without editing this file.
set(EMBEDDED_NOMINAL ${CMAKE_BINARY_DIR}/generated/embedded_nominal_scenario.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_NOMINAL}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/nominal_drive.yaml
          -DOUTPUT=${EMBEDDED_NOMINAL} -DSYMBOL=kEmbeddedNominalScenario
          -P ${CMAKE_SOURCE_DIR}/cmake/Embed.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nominal_drive.yaml ${CMAKE_SOURCE_DIR}/cmake/Embed.cmake
  COMMENT "Embedding the default scenario")

file(GLOB scenario_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(golfdrive_scenarios STATIC ${scenario_sources} ${EMBEDDED_NOMINAL})
target_link_libraries(golfdrive_scenarios PUBLIC
  golfdrive_ballflight golfdrive_optim golfdrive_core
  yaml-cpp nlohmann_json::nlohmann_json)
# The physics modules that exist so far.
foreach(module impact shaft golfer)
  if(TARGET golfdrive_${module})
    target_link_libraries(golfdrive_scenarios PUBLIC golfdrive_${module})
  endif()
endforeach()

find_package(PNG REQUIRED)
target_link_libraries(golfdrive_scenarios PUBLIC PNG::PNG)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(golfdrive ${cli_sources})
target_link_libraries(golfdrive PRIVATE golfdrive_scenarios CLI11::CLI11)
# Replay frames render Simbody decorations off screen with Mesa (OSMesa,
# libosmesa6-dev): no display needed. Link the OSMesa library alone, not
# libGL or GLU (simbody-notes.md).
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
target_link_libraries(golfdrive_scenarios PUBLIC ${OSMESA_LIBRARY})
