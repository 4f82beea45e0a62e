# ctest deb_package: `cpack -G DEB` writes the rotor and rotor-dev packages; dpkg-deb shows that
# rotor depends on Debian's runtime packages (dpkg-shlibdeps) and the fonts, and holds the program,
# its man page and the cases; rotor-dev holds the headers and the CMake package. Nothing is
# installed (an install is a manual step: docs/cli.md "Installing").
# -D arguments: BUILD_DIR, WORK_DIR.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND cpack -G DEB -B ${WORK_DIR} --config ${BUILD_DIR}/CPackConfig.cmake
                WORKING_DIRECTORY ${BUILD_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack failed (${rc}):\n${out}\n${err}")
endif()
file(GLOB runtime ${WORK_DIR}/rotor_*.deb)
file(GLOB development ${WORK_DIR}/rotor-dev_*.deb)
list(LENGTH runtime n_runtime)
list(LENGTH development n_development)
if(NOT n_runtime EQUAL 1 OR NOT n_development EQUAL 1)
  message(FATAL_ERROR "expected one rotor_*.deb and one rotor-dev_*.deb in ${WORK_DIR}")
endif()

function(expect_in package what)  # every further argument must occur in `dpkg-deb what`'s output
  execute_process(COMMAND dpkg-deb ${what} ${package} OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb ${what} ${package} failed")
  endif()
  foreach(needle ${ARGN})
    string(FIND "${text}" "${needle}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "dpkg-deb ${what} ${package}: no '${needle}' in\n${text}")
    endif()
  endforeach()
endfunction()

expect_in(${runtime} -I "Package: rotor" "Depends:" "libcairo2" "libpango-1.0-0" "libc6"
          "fonts-dejavu-core" "liblapack3")
expect_in(${runtime} -c "./usr/bin/rotor" "./usr/share/man/man1/rotor.1"
          "./usr/share/doc/rotor/docs/case-file.md" "./usr/share/rotor/cases/thesis/report.toml")
expect_in(${development} -I "Package: rotor-dev" "libeigen3-dev" "libtomlplusplus-dev")
expect_in(${development} -c "./usr/include/rotor/io/case_file.hpp"
          "./usr/lib/cmake/rotor/rotorConfig.cmake" "librotor_core.a" "librotor_io.a")
# The program is not in the -dev package, nor the library in the program's.
execute_process(COMMAND dpkg-deb -c ${runtime} OUTPUT_VARIABLE text)
string(FIND "${text}" "librotor_core.a" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "${runtime} holds the static library")
endif()
