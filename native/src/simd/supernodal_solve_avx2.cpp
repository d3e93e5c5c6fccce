// The supernodal solve for AVX2 + FMA (see supernodal_solve_kernel.h); native/CMakeLists.txt
// compiles this file alone with -mavx2 -mfma on x86-64. Eigen is renamed here so that its
// templates, instantiated for AVX2, never merge at link time with the baseline ones of the
// rest of the library (same names, different code: the linker would keep either).
#include "simd/supernodal_solve_kernel.h"

#if defined(__AVX2__) && defined(__FMA__)
#define Eigen EigenAvx2
#include <Eigen/Core>

namespace spheremesh::avx2_kernel {
const bool built = true;
#include "simd/supernodal_solve_kernel.inl"
}  // namespace spheremesh::avx2_kernel
#undef Eigen
#else
namespace spheremesh::avx2_kernel {
const bool built = false;
void solve_permuted(const SupernodalFactorView&, double*, std::ptrdiff_t, std::ptrdiff_t, double*,
                    unsigned char*) {}
}  // namespace spheremesh::avx2_kernel
#endif
