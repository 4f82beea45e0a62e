# A project outside rotor's tree that uses the installed library through its CMake package
# (tests/install/install_test.cmake configures it against a temporary install prefix).
cmake_minimum_required(VERSION 3.25)
project(rotor_consumer LANGUAGES CXX)
find_package(rotor 0.1 CONFIG REQUIRED)
add_executable(thesis_table3 thesis_table3.cpp)
target_link_libraries(thesis_table3 PRIVATE rotor::rotor)
target_compile_features(thesis_table3 PRIVATE cxx_std_20)
