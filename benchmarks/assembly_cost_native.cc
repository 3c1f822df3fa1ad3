// The assembly-cost driver compiled with -O3 -march=native (see
// CMakeLists.txt): how much do vectorized nested Sacado numbers gain? The
// "plugin AD" variant here is still the library's code (default flags); the
// line "local copy of library AD" is the same algorithm compiled with this
// file's flags.
#define FDAS_BENCH_COPY_OF_LIBRARY_AD
#include "assembly_cost.cc"
