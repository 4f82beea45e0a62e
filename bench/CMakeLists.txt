# bench/: Google Benchmark programs (never run by ctest; scripts/bench builds Release and runs
# them all). Add one with
#   rotor_add_benchmark(NAME SOURCES x_bench.cpp LIBS rotor::io ...)
# Every benchmark executable is named *_bench so that scripts/bench finds it; each links the
# shared model builders of bench/support/ (benchmark_rotor.hpp).
find_package(benchmark REQUIRED)

add_library(rotor_bench_support STATIC support/benchmark_rotor.cpp)
target_include_directories(rotor_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotor_bench_support PUBLIC rotor::core PRIVATE rotor_warnings)

function(rotor_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} rotor_bench_support benchmark::benchmark_main
                                        OpenMP::OpenMP_CXX rotor_warnings)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_definitions(${name} PRIVATE ROTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

rotor_add_benchmark(element_stiffness_bench SOURCES element_stiffness_bench.cpp LIBS rotor::core)
rotor_add_benchmark(speed_point_bench SOURCES speed_point_bench.cpp LIBS rotor::core)
rotor_add_benchmark(sweep_bench SOURCES sweep_bench.cpp LIBS rotor::core)
rotor_add_benchmark(critical_speeds_bench SOURCES critical_speeds_bench.cpp LIBS rotor::core)
rotor_add_benchmark(fe_response_bench SOURCES fe_response_bench.cpp LIBS rotor::core)
rotor_add_benchmark(report_bench SOURCES report_bench.cpp LIBS rotor::report rotor::plot rotor::io)
rotor_add_benchmark(beam_theory_sweep_bench SOURCES beam_theory_sweep_bench.cpp LIBS rotor::core)
rotor_add_benchmark(campbell_bench SOURCES campbell_bench.cpp LIBS rotor::core)
rotor_add_benchmark(study_bench SOURCES study_bench.cpp LIBS rotor::study rotor_io_internal)
