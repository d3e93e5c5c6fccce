// The leaf kernels for AVX2 (see leaf_kernels.h); native/engine_sources.cmake compiles this file
// alone with -mavx2 -ffp-contract=off on x86-64.
#include <algorithm>
#include <cmath>

#include "simd/leaf_kernels.h"

#define SPHEREMESH_LEAF_KERNELS_NAMESPACE avx2_kernel
#define SPHEREMESH_LEAF_KERNELS_EIGEN EigenAvx2Leaf
#if defined(__AVX2__)
#define SPHEREMESH_LEAF_KERNELS_TARGETED 1
#else
#define SPHEREMESH_LEAF_KERNELS_TARGETED 0
#endif
#include "simd/leaf_kernels_isa.inl"
