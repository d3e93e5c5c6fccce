#pragma once
// The instruction sets that both the processor and the operating system support, for the kernels
// picked at run time (leaf_kernels.h, supernodal_solve_kernel.h). Read once, with CPUID and
// XGETBV: __builtin_cpu_supports needs compiler-rt's __cpu_model, which zig's toolchain (the
// portable wheels) cannot link into a shared module. Private to the library.
//
// SPHEREMESH_KERNELS=baseline or avx2 in the environment caps what is used (the golden tests run
// every kernel build that way); it never enables what the processor lacks. Any other value,
// avx512 included, leaves the detection as it is.
namespace spheremesh {

struct CpuFeatures {
  bool avx2 = false;
  bool fma = false;
  bool avx512 = false;  // F, VL, DQ and BW: what the AVX-512 leaf kernels are compiled for
};

const CpuFeatures& cpu_features();

/// The kernel build that cpu_features() selects: "baseline", "avx2" or "avx512".
const char* kernel_build_name();

}  // namespace spheremesh
