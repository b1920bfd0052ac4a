# `cmake --install build [--prefix DIR]`: the physics and optimisation
# libraries (core, ballflight, impact, shaft, golfer, optim) as static
# libraries, their headers under include/golfdrive/<module>/, the golfdrive
# command, and golfdriveConfig.cmake, so that a C++ project writes
#   find_package(golfdrive REQUIRED)
#   target_link_libraries(app PRIVATE golfdrive::ballflight)
# The scenarios/ layers stay inside the command (they are its front end).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(golfdrive_installed_modules core ballflight impact shaft golfer optim)
set(golfdrive_include_dest ${CMAKE_INSTALL_INCLUDEDIR}/golfdrive)

foreach(module ${golfdrive_installed_modules})
  set(target golfdrive_${module})
  # Headers are included as "module/name.h" from the source root while
  # building, and from include/golfdrive once installed.
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${golfdrive_include_dest}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  # A module's headers, without the ones internal to its sources.
  file(GLOB headers ${CMAKE_SOURCE_DIR}/${module}/*.h)
  list(FILTER headers EXCLUDE REGEX "(_internal|_impl)\\.h$")
  install(FILES ${headers} DESTINATION ${golfdrive_include_dest}/${module})
endforeach()

install(TARGETS golfdrive_core golfdrive_ballflight golfdrive_impact golfdrive_shaft
                golfdrive_golfer golfdrive_optim
        EXPORT golfdriveTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS golfdrive RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT golfdriveTargets NAMESPACE golfdrive::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/golfdrive)

configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/golfdriveConfig.cmake.in
  ${CMAKE_BINARY_DIR}/golfdriveConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/golfdrive)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/golfdriveConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/golfdriveConfig.cmake ${CMAKE_BINARY_DIR}/golfdriveConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/golfdrive)
