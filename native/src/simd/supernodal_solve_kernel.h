#pragma once
// The supernodal triangular solves of SupernodalCholesky, behind a plain-pointer interface so
// that the same source is compiled twice: for the baseline x86-64 target (SSE2) and for
// AVX2 + FMA, where Eigen's dense kernels use wider vectors and fused multiply-adds.
// SupernodalCholesky picks one at run time. Private to the library.
#include <cstddef>

namespace spheremesh {

/// A CHOLMOD supernodal factor, read-only (cholmod_factor's arrays, int indices).
struct SupernodalFactorView {
  const int* super;          // supernode s owns columns super[s] .. super[s+1]-1
  const int* pi;             // its row indices are rows[pi[s] .. pi[s+1]-1]
  const int* px;             // its values start at values[px[s]], column-major, pi-height
  const int* rows;
  const double* values;
  const int* row_supernode;  // per row, the supernode owning it
  int supernodes;
  int max_outside;           // most rows a supernode has below its own columns
};

/// Forward and backward solve in the factor's ordering on `rhs`, n x m row-major, in place.
/// `below` holds max_outside * m doubles, `live` supernodes bytes; both are scratch.
using SupernodalSolveKernel = void (*)(const SupernodalFactorView& factor, double* rhs,
                                       std::ptrdiff_t n, std::ptrdiff_t m, double* below,
                                       unsigned char* live);

namespace baseline_kernel {
void solve_permuted(const SupernodalFactorView& factor, double* rhs, std::ptrdiff_t n,
                    std::ptrdiff_t m, double* below, unsigned char* live);
}
namespace avx2_kernel {
/// Defined only when the compiler can target AVX2 + FMA (x86-64); check avx2_kernel_built.
void solve_permuted(const SupernodalFactorView& factor, double* rhs, std::ptrdiff_t n,
                    std::ptrdiff_t m, double* below, unsigned char* live);
extern const bool built;
}

}  // namespace spheremesh
