// The leaf kernels for the baseline target (see leaf_kernels.h).
#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include "simd/leaf_kernels.h"

namespace spheremesh::baseline_kernel {
#include "simd/leaf_kernels.inl"
}  // namespace spheremesh::baseline_kernel
