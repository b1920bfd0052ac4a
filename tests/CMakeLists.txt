find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per folder tests/<name>/ (its *.cpp files), labelled
# <name>. The folders mirror the code: a module's (core, ballflight,
# impact, shaft, golfer and its golfer_flexible and feasibility parts,
# optim) links only that module and what it depends on; a layer of
# scenarios/ (drive, config, io, replay, diagnose) links that layer; the
# tasks' folders (tasks for the registry, noise, optimize, reference,
# sweep, shaft_task, and hostile for hostile and unlucky input across the
# layers) link the tasks. A folder not in the table below is an
# error, so a new one says what it tests. Tests that take long live in test suites whose name starts with
# "Slow" (ctest name "<folder>.Slow..."); the README's test command leaves
# them out and `./test.sh --slow` runs them too.
set(test_links_core golfdrive_core)
set(test_links_ballflight golfdrive_ballflight)
set(test_links_impact golfdrive_impact)
set(test_links_optim golfdrive_optim)
set(test_links_shaft golfdrive_shaft)
set(test_links_golfer golfdrive_golfer)
set(test_links_golfer_flexible golfdrive_golfer)
set(test_links_feasibility golfdrive_golfer)
find_package(PNG REQUIRED)
set(test_links_drive golfdrive_config PNG::PNG)  # its CLI test reads the written plots
set(test_links_config golfdrive_config)
set(test_links_io golfdrive_io)
set(test_links_replay golfdrive_replay)
set(test_links_diagnose golfdrive_diagnose)
set(test_links_swing_diagnose golfdrive_swing_diagnose)
foreach(task tasks noise optimize reference sweep shaft_task hostile)
  set(test_links_${task} golfdrive_tasks)
endforeach()
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  if(NOT DEFINED test_links_${name})
    message(FATAL_ERROR "tests/${name}: add the libraries it tests to tests/CMakeLists.txt")
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${test_links_${name}} GTest::gtest_main GTest::gmock)
  target_compile_definitions(test_${name} PRIVATE
    GOLFDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GOLFDRIVE_BINARY="$<TARGET_FILE:golfdrive>")
  add_dependencies(test_${name} golfdrive)
  gtest_discover_tests(test_${name}
    TEST_PREFIX "${name}."
    PROPERTIES LABELS ${name}
    DISCOVERY_TIMEOUT 120)
endforeach()
add_subdirectory(fuzz)  # the command-line fuzz campaign (Python, no test program)
add_subdirectory(install)  # cmake --install and a find_package(golfdrive) consumer
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)  # the Python module's pytest suite
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt)
  add_subdirectory(mpi)  # campaigns under mpirun -np 2 and -np 3
endif()
