# core: what every module shares and nothing golf-specific depends on beyond
# units: SI/golf unit conversions, the golf ball, the input-error type, the version stamp and
# the content hash recorded in results.
add_library(golfdrive_core STATIC
  ball.cpp
  launch.cpp
  sha256.cpp
  ${GOLFDRIVE_VERSION_CPP})
add_dependencies(golfdrive_core golfdrive_version_stamp)
set_source_files_properties(${GOLFDRIVE_VERSION_CPP} PROPERTIES GENERATED TRUE)
# Include directories: cmake/Install.cmake (the source root, or the installed include/golfdrive).
target_link_libraries(golfdrive_core PRIVATE OpenSSL::Crypto)
