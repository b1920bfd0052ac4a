# config/: reading scenario files. The strict YAML reader, the scenario and
# each section's reader (golfer, club, clubhead, drive, flight), the sweep,
# noise and optimize formats. Produces parameters; runs nothing.
set(EMBEDDED_NOMINAL ${CMAKE_BINARY_DIR}/generated/embedded_nominal_scenario.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_NOMINAL}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_SOURCE_DIR}/scenarios/nominal_drive.yaml
          -DOUTPUT=${EMBEDDED_NOMINAL} -DSYMBOL=kEmbeddedNominalScenario
          -P ${CMAKE_SOURCE_DIR}/cmake/Embed.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/nominal_drive.yaml ${CMAKE_SOURCE_DIR}/cmake/Embed.cmake
  COMMENT "Embedding the default scenario")
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(golfdrive_config STATIC ${sources} ${EMBEDDED_NOMINAL})
target_link_libraries(golfdrive_config PUBLIC golfdrive_drive yaml-cpp)
