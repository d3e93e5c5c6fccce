// The leaf kernels for AVX-512 (see leaf_kernels.h); native/CMakeLists.txt compiles this file
// alone with -mavx512f -mavx512vl -mavx512dq -mavx512bw -ffp-contract=off on x86-64 (and
// -mfma, which Eigen requires beside AVX-512; without contraction it changes no result). The 33
// width lanes are two registers and a scalar here, not four and a scalar. Eigen is renamed as
// in leaf_kernels_avx2.cpp.
#include <algorithm>
#include <cmath>

#include "simd/leaf_kernels.h"

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__AVX512BW__)
#define Eigen EigenAvx512Leaf
// GCC 12's avx512fintrin.h trips its own -Wuninitialized on _mm512_undefined_* (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace spheremesh::avx512_kernel {
const bool leaf_kernels_built = true;
#include "simd/leaf_kernels.inl"
}  // namespace spheremesh::avx512_kernel
#pragma GCC diagnostic pop
#undef Eigen
#else
namespace spheremesh::avx512_kernel {
const bool leaf_kernels_built = false;
const LeafKernels leaf_kernels = baseline_kernel::leaf_kernels;
}  // namespace spheremesh::avx512_kernel
#endif
