#pragma once
// The instruction sets that both the processor and the operating system support, for the kernels
// picked at run time (leaf_kernels.h, supernodal_solve_kernel.h). Read once, with CPUID and
// XGETBV: __builtin_cpu_supports needs compiler-rt's __cpu_model, which zig's toolchain (the
// portable wheels) cannot link into a shared module. Private to the library.
namespace spheremesh {

struct CpuFeatures {
  bool avx2 = false;
  bool fma = false;
  bool avx512 = false;  // F, VL, DQ and BW: what the AVX-512 leaf kernels are compiled for
};

const CpuFeatures& cpu_features();

}  // namespace spheremesh
