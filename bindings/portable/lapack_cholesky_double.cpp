// LAPACK's DPOTRF, the one LAPACK routine CHOLMOD's supernodal factorisation calls, from
// Eigen's LAPACK sources (lapack/cholesky.cpp) for the double scalar type.
#include <complex>

#define SCALAR double
#define SCALAR_SUFFIX d
#define SCALAR_SUFFIX_UP "D"
#define ISCOMPLEX 0
#include "cholesky.cpp"
