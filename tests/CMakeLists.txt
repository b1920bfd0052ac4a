find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per folder tests/<name>/ (its *.cpp files), labelled
# <name>. Every test program links the scenarios library (and through it
# every module), so tests can use the YAML loaders and units. Tests that
# take long live in test suites whose name starts with "Slow" (ctest name
# "<folder>.Slow..."); the README's test command leaves them out and
# `./test.sh --slow` runs them too.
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
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE golfdrive_tasks GTest::gtest_main GTest::gmock)
  target_compile_definitions(test_${name} PRIVATE
    GOLFDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GOLFDRIVE_BINARY="$<TARGET_FILE:golfdrive>")
  add_dependencies(test_${name} golfdrive)
  gtest_discover_tests(test_${name}
    TEST_PREFIX "${name}."
    PROPERTIES LABELS ${name}
    DISCOVERY_TIMEOUT 120)
endforeach()
