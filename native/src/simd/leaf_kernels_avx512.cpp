// The leaf kernels for AVX-512 (see leaf_kernels.h); native/engine_sources.cmake compiles this
// file alone with -mavx512f -mavx512vl -mavx512dq -mavx512bw -ffp-contract=off on x86-64 (and
// -mfma, which Eigen requires beside AVX-512; without contraction it changes no result). The 33
// width lanes are two registers and a scalar here, not four and a scalar.
#include <algorithm>
#include <cmath>

#include "simd/leaf_kernels.h"

#define SPHEREMESH_LEAF_KERNELS_NAMESPACE avx512_kernel
#define SPHEREMESH_LEAF_KERNELS_EIGEN EigenAvx512Leaf
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__AVX512BW__)
#define SPHEREMESH_LEAF_KERNELS_TARGETED 1
#else
#define SPHEREMESH_LEAF_KERNELS_TARGETED 0
#endif
#include "simd/leaf_kernels_isa.inl"
