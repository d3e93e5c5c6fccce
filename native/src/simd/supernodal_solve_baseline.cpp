// The supernodal solve for the baseline target (see supernodal_solve_kernel.h).
#include <Eigen/Core>

#include "simd/supernodal_solve_kernel.h"

namespace spheremesh::baseline_kernel {
#include "simd/supernodal_solve_kernel.inl"
}  // namespace spheremesh::baseline_kernel
