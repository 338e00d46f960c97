# The large headers nearly every file of a program parses (its own ones first, then Eigen and the
# standard containers), compiled once per program instead of once per file: about 2.5 s less per
# test file under the sanitizers (tests/README.md "Build time"). CMake's
# CMAKE_DISABLE_PRECOMPILE_HEADERS=ON gives the plain build.
set(BIRP_COMMON_HEADERS <Eigen/Geometry> <array> <span> <string> <vector>)

function(birp_precompile_headers target)
  target_precompile_headers(${target} PRIVATE ${ARGN} ${BIRP_COMMON_HEADERS})
endfunction()
