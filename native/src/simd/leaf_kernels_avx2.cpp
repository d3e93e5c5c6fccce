// The leaf kernels for AVX2 (see leaf_kernels.h); native/CMakeLists.txt compiles this file
// alone with -mavx2 -ffp-contract=off on x86-64. Eigen is renamed here so that its templates,
// instantiated for AVX2, never merge at link time with the baseline ones.
#include <algorithm>
#include <cmath>

#include "simd/leaf_kernels.h"

#if defined(__AVX2__)
#define Eigen EigenAvx2Leaf
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace spheremesh::avx2_kernel {
const bool leaf_kernels_built = true;
#include "simd/leaf_kernels.inl"
}  // namespace spheremesh::avx2_kernel
#undef Eigen
#else
namespace spheremesh::avx2_kernel {
const bool leaf_kernels_built = false;
const LeafKernels leaf_kernels = baseline_kernel::leaf_kernels;
}  // namespace spheremesh::avx2_kernel
#endif
