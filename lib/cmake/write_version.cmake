# Writes generated/rotor/version.hpp from version.hpp.in with the source tree's `git describe`
# (or "unknown" outside a checkout). Run at every build by the rotor_version target, so a program
# built after a commit or an edit names that source, not the one CMake was configured on;
# configure_file leaves the header untouched when the text is the same, so nothing recompiles
# then. Variables: SOURCE_DIR, INPUT, OUTPUT.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE ROTOR_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT ROTOR_GIT_DESCRIBE)
  set(ROTOR_GIT_DESCRIBE "unknown")
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
