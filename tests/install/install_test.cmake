# ctest -R install: `cmake --install` into a temporary prefix, then
#  1. a consumer project outside the tree (tests/consumer/) finds the package with
#     find_package(rotor CONFIG), links rotor::rotor and reproduces thesis Table 3;
#  2. the installed program, run from another directory on the installed cases, writes the
#     thesis report whose Markdown equals tests/golden/thesis/report.md (version replaced);
#  3. the installed man page and CMake version file are where they belong.
# -D arguments: SOURCE_DIR, BUILD_DIR, WORK_DIR, GENERATOR, LAUNCHER (may be empty).
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/elsewhere)
set(prefix ${WORK_DIR}/prefix)

function(run_or_fail what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR}/elsewhere)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run_or_fail("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/rotor share/man/man1/rotor.1 share/doc/rotor/docs/case-file.md
        include/rotor/io/case_file.hpp lib/cmake/rotor/rotorConfig.cmake
        lib/cmake/rotor/rotorConfigVersion.cmake share/rotor/cases/thesis/report.toml)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

set(launcher_args)
if(LAUNCHER)
  set(launcher_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run_or_fail("configuring tests/consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer
            -B ${WORK_DIR}/consumer -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
            -DCMAKE_PREFIX_PATH=${prefix} ${launcher_args})
run_or_fail("building tests/consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run_or_fail("thesis_table3" ${WORK_DIR}/consumer/thesis_table3
            ${prefix}/share/rotor/cases/thesis/case2-full-2el.toml)
message(STATUS "${last_output}")

run_or_fail("rotor --version" ${prefix}/bin/rotor --version)
string(STRIP "${last_output}" version_line)
string(REGEX REPLACE "^rotor " "" version "${version_line}")
run_or_fail("installed rotor report" ${prefix}/bin/rotor report
            ${prefix}/share/rotor/cases/thesis --out out --quiet)
file(READ ${WORK_DIR}/elsewhere/out/thesis/report.md actual)
string(REPLACE "${version}" "{VERSION}" actual "${actual}")
file(READ ${SOURCE_DIR}/tests/golden/thesis/report.md golden)
if(NOT actual STREQUAL golden)
  message(FATAL_ERROR "the installed rotor's thesis report.md differs from "
                      "tests/golden/thesis/report.md: diff ${WORK_DIR}/elsewhere/out/thesis/report.md")
endif()
