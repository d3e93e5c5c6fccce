#include "simd/cpu_features.h"

#include <cstdlib>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace spheremesh {
namespace {

CpuFeatures detect_cpu_features() {
  CpuFeatures features;
#if defined(__x86_64__) || defined(__i386__)
  unsigned eax, ebx, ecx, edx;
  if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx) || !(ecx & bit_OSXSAVE) || !(ecx & bit_AVX)) return features;
  const bool fma = ecx & bit_FMA;
  unsigned xcr0, xcr0_high;
  __asm__("xgetbv" : "=a"(xcr0), "=d"(xcr0_high) : "c"(0));
  const bool saves_ymm = (xcr0 & 0x06) == 0x06;  // the OS saves the SSE and AVX registers
  const bool saves_zmm = (xcr0 & 0xe6) == 0xe6;  // and the opmask and upper ZMM registers
  if (!saves_ymm || !__get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx)) return features;
  features.avx2 = ebx & bit_AVX2;
  features.fma = fma;
  features.avx512 = saves_zmm && (ebx & bit_AVX512F) && (ebx & bit_AVX512VL) && (ebx & bit_AVX512DQ) &&
                    (ebx & bit_AVX512BW);
#endif
  return features;
}

CpuFeatures capped_by_environment(CpuFeatures features) {
  const char* cap = std::getenv("SPHEREMESH_KERNELS");
  if (cap != nullptr && std::strcmp(cap, "baseline") == 0) return CpuFeatures{};
  if (cap != nullptr && std::strcmp(cap, "avx2") == 0) features.avx512 = false;
  return features;
}

}  // namespace

const CpuFeatures& cpu_features() {
  static const CpuFeatures features = capped_by_environment(detect_cpu_features());
  return features;
}

const char* kernel_build_name() {
  const CpuFeatures& features = cpu_features();
  return features.avx512 ? "avx512" : features.avx2 ? "avx2" : "baseline";
}

CpuFeatures capped_by_environment(CpuFeatures features) {
  const char* cap = std::getenv("SPHEREMESH_KERNELS");
  if (cap != nullptr && std::strcmp(cap, "baseline") == 0) return CpuFeatures{};
  if (cap != nullptr && std::strcmp(cap, "avx2") == 0) features.avx512 = false;
  return features;
}

}  // namespace spheremesh
