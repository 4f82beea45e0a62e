# libFuzzer targets (issue 7), built only with -DROTOR_FUZZ=ON and clang++. The top-level
# CMakeLists.txt then compiles the libraries with -fsanitize=fuzzer-no-link,address,undefined so
# that the fuzzer sees their coverage; scripts/fuzz builds and runs every target for a bounded
# time, seeded from fuzz/corpus/<target>/.
#
# fuzz_case_file: parse_case + validation + one exact solve at one speed + the result writers.
# fuzz_report_definition: load_report_definition + check_case_references on a report.toml beside
#   copies of the case files of cases/thesis/ and tests/report/ (no solve, no drawing).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ROTOR_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

function(rotor_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} rotor_warnings)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

rotor_add_fuzzer(fuzz_case_file fuzz_case_file.cpp rotor::io nlohmann_json::nlohmann_json)
rotor_add_fuzzer(fuzz_report_definition fuzz_report_definition.cpp rotor::report)
target_compile_definitions(fuzz_report_definition PRIVATE ROTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
