# The large headers nearly every file of a program parses (Eigen, GoogleTest, the standard
# containers), compiled once per program instead of once per file: about 2.5 s less per test file
# under the sanitizers, most of what the CI's build stages spend outside template instantiation
# (tests/README.md "Build time"). Off gives the plain build, which also checks that every file
# includes what it uses.
option(BIRP_PRECOMPILE_HEADERS "Precompile the headers shared by a program's files" ON)

set(BIRP_COMMON_HEADERS <Eigen/Geometry> <array> <span> <string> <vector>)

function(birp_precompile_headers target)
  if(BIRP_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE ${BIRP_COMMON_HEADERS} ${ARGN})
  endif()
endfunction()
