# The command-line fuzz campaign (fuzz_cli.py, Python 3 standard library):
# damaged scenario, golfer, club, schedule, measured-shot CSV and replay
# files and bad options, each run through the real golfdrive binary. Every
# case must end in exit code 0 (with clean outputs) or 2 (with a message
# naming the input); see the script's header for the checks.
#
#   Fuzz.Quick  300 cases, seed 1: part of the README's fast test command.
#               Its cases take well under a second each, so a 10 s timeout
#               still leaves a tenfold margin on a loaded machine while a
#               hanging case costs little of the 2-minute budget.
#   Fuzz.Slow   10,000 cases, seed 2 (left out by -E '\.Slow').
#
# Re-run one case: python3 tests/fuzz/fuzz_cli.py --binary build/bin/golfdrive
#   --scenarios scenarios --work /tmp/fuzz --seed S --index I -v
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "tests/fuzz: no Python 3 interpreter found; Fuzz.Quick and Fuzz.Slow are not registered")
  return()
endif()

set(fuzz_common
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_cli.py
  --binary $<TARGET_FILE:golfdrive>
  --scenarios ${CMAKE_SOURCE_DIR}/scenarios
  --jobs 2)

# Under ASan + UBSan (./test.sh --sanitize) a case runs about 4 times
# slower: the time limits grow with it, so a time-out still means a hang.
set(fuzz_timeout_scale 1)
if(GOLFDRIVE_SANITIZE)
  set(fuzz_timeout_scale 4)
  list(APPEND fuzz_common --sanitized)  # no address-space limit: ASan's shadow needs it
endif()
math(EXPR quick_timeout "10 * ${fuzz_timeout_scale}")
math(EXPR slow_timeout "20 * ${fuzz_timeout_scale}")
add_test(NAME Fuzz.Quick
  COMMAND ${fuzz_common} --seed 1 --count 300 --timeout ${quick_timeout}
          --work ${CMAKE_CURRENT_BINARY_DIR}/quick)
add_test(NAME Fuzz.Slow
  COMMAND ${fuzz_common} --seed 2 --count 10000 --timeout ${slow_timeout}
          --work ${CMAKE_CURRENT_BINARY_DIR}/slow)

# Each runs two golfdrive processes at once: ctest -j counts them as two.
math(EXPR quick_ctest_timeout "600 * ${fuzz_timeout_scale}")
set_tests_properties(Fuzz.Quick PROPERTIES LABELS fuzz PROCESSORS 2 TIMEOUT ${quick_ctest_timeout})
set_tests_properties(Fuzz.Slow PROPERTIES LABELS fuzz PROCESSORS 2 TIMEOUT 21600)
