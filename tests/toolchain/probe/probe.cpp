// Built with -DCMAKE_CXX_FLAGS=-O2 on the command line: the user's flags must arrive too.
#ifndef __OPTIMIZE__
#error "the user's CMAKE_CXX_FLAGS (-O2) did not reach the compiler"
#endif

// Floating-point arguments and arithmetic, so that the object records its FP ABI and unit.
double probe_scale(double x, float y) {
  return x * static_cast<double>(y);
}
