# `cmake --install`: the rotor program, its man page and docs, the example cases, and the solver
# library (lib/: rotor_core, rotor_io) with its public headers and an exported CMake package, so
# that another project does
#   find_package(rotor 0.1 CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE rotor::rotor)
# Report templates are embedded in the program at build time (report/report/embed_templates.cmake),
# so the installed program needs no template folder and runs from any directory.
include(GNUInstallDirs)
# `make install` and cpack install what is built and build nothing first (as `cmake --install`):
# packaging after `cmake --build` does not rebuild the test suite (ctest deb_package).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
include(CMakePackageConfigHelpers)

# rotor::rotor: the whole library (the case-file reader and result writers with the solvers).
add_library(rotor_library INTERFACE)
target_link_libraries(rotor_library INTERFACE rotor_io rotor_core)
set_target_properties(rotor_library PROPERTIES EXPORT_NAME rotor)
set_target_properties(rotor_core PROPERTIES EXPORT_NAME core)
set_target_properties(rotor_io PROPERTIES EXPORT_NAME io)
# The static libraries name rotor_warnings PRIVATE: CMake 3.25 exports it as a link-only
# dependency (its compile flags do not reach consumers), so it must be in the export set.
set_target_properties(rotor_warnings PROPERTIES EXPORT_NAME warnings)
target_include_directories(rotor_core PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rotor_io PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS rotor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS rotor_core rotor_io rotor_io_internal rotor_library rotor_warnings EXPORT rotorTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/include/rotor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT development)

set(rotor_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/rotor)
install(EXPORT rotorTargets NAMESPACE rotor:: DESTINATION ${rotor_cmake_dir} COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rotorConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rotorConfig.cmake
                              INSTALL_DESTINATION ${rotor_cmake_dir})
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotorConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rotorConfig.cmake ${PROJECT_BINARY_DIR}/rotorConfigVersion.cmake
        DESTINATION ${rotor_cmake_dir} COMPONENT development)

install(FILES ${PROJECT_SOURCE_DIR}/docs/rotor.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/ARCHITECTURE.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        COMPONENT runtime PATTERN rotor.1 EXCLUDE)
# The thesis cases and the examples, to run from anywhere: rotor report /usr/share/rotor/cases/thesis
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases DESTINATION ${CMAKE_INSTALL_DATADIR}/rotor COMPONENT runtime)

# CPack: `cpack -G DEB` in the build folder writes two Debian packages, rotor_<v>_<arch>.deb (the
# program, man page, docs, cases; `apt install ./rotor_*.deb`) and rotor-dev_<v>_<arch>.deb (the
# static library, headers and CMake package). The program's library dependencies come from
# dpkg-shlibdeps (Debian's runtime packages: libcairo2, libpango-1.0-0, liblapack3, libgomp1,
# ...); figures need a font besides (the DejaVu fonts the plots are drawn with).
set(CPACK_PACKAGE_NAME rotor)
set(CPACK_PACKAGE_VENDOR "rotor")
set(CPACK_PACKAGE_CONTACT "rotor maintainers <rotor@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME rotor)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME rotor-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# What find_package(rotor CONFIG) finds in turn (rotorConfig.cmake.in).
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "libeigen3-dev, libfmt-dev, libtomlplusplus-dev, libspectra-dev, nlohmann-json3-dev, liblapack-dev, libgomp1")
find_program(ROTOR_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(ROTOR_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
else()
  message(STATUS "dpkg-shlibdeps not found: the .deb will list only fonts-dejavu-core")
endif()
include(CPack)
