// The part the leaf-kernel builds for wider instruction sets share (leaf_kernels_avx2.cpp,
// leaf_kernels_avx512.cpp): each defines, then includes this file after leaf_kernels.h,
//   SPHEREMESH_LEAF_KERNELS_NAMESPACE  its namespace in spheremesh (avx2_kernel, ...)
//   SPHEREMESH_LEAF_KERNELS_EIGEN      the name Eigen takes in it
//   SPHEREMESH_LEAF_KERNELS_TARGETED   1 when the compiler targets the instruction set, else 0
// Eigen is renamed so that its templates, instantiated for that instruction set, never merge at
// link time with the baseline ones. A build the compiler cannot target says so
// (leaf_kernels_built false) and hands out the baseline kernels.
#if SPHEREMESH_LEAF_KERNELS_TARGETED
#define Eigen SPHEREMESH_LEAF_KERNELS_EIGEN
// GCC 12's avx512fintrin.h trips its own -Wuninitialized on _mm512_undefined_* (GCC bug 105593);
// the baseline build of the same kernels keeps the warning for our own code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace spheremesh::SPHEREMESH_LEAF_KERNELS_NAMESPACE {
const bool leaf_kernels_built = true;
#include "simd/leaf_kernels.inl"
}  // namespace spheremesh::SPHEREMESH_LEAF_KERNELS_NAMESPACE
#pragma GCC diagnostic pop
#undef Eigen
#else
namespace spheremesh::SPHEREMESH_LEAF_KERNELS_NAMESPACE {
const bool leaf_kernels_built = false;
const LeafKernels leaf_kernels = baseline_kernel::leaf_kernels;
}  // namespace spheremesh::SPHEREMESH_LEAF_KERNELS_NAMESPACE
#endif
