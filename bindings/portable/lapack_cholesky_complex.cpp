// LAPACK's ZPOTRF, the one LAPACK routine CHOLMOD's supernodal factorisation calls, from
// Eigen's LAPACK sources (lapack/cholesky.cpp) for the complex scalar type.
#include <complex>

#define SCALAR std::complex<double>
#define SCALAR_SUFFIX z
#define SCALAR_SUFFIX_UP "Z"
#define REAL_SCALAR_SUFFIX d
#define ISCOMPLEX 1
#include "cholesky.cpp"
