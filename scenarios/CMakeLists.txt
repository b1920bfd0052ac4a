# scenarios: the YAML scenario files (this folder, clubs/, golfers/,
# schedules/, experiments/) and the code that joins the modules into drives
# and runs them, in layers whose arrows all point down:
#
#   cli/ (cli/bench/)  the golfdrive command: parses options, calls a task
#   python/            the Python module golfdrive (pybind11), beside cli/
#   tasks/             simulate, flight, impact, shaft, optimize, sweep,
#                      noise, reference: run a scenario, write its results
#   diagnose/ replay/  measured shots -> cause -> fitted extension; a run's
#                      replay (capture, file, render, frames)
#   io/                results writers, the measured-shot CSV, plots, PNG
#   config/            the strict YAML reader, the scenario file and each
#                      section's reader, the sweep/noise/optimize formats
#   drive/             the drive (golfer + club + impact + flight), its
#                      parts, the swing cost and the schedule space
#   (the modules)      golfer, shaft, impact, ballflight, optim, core
#
# Each layer is a static library that links only the layers below it, so an
# include that points up fails to link. New sources in a layer's folder are
# picked up without editing its CMakeLists.txt.
foreach(layer drive config io replay diagnose swing_diagnose tasks cli)
  add_subdirectory(${layer})
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
