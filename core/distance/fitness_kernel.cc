#include "core/distance/fitness_kernel.h"

namespace psoloc {

bool fitness_kernel_supported(FitnessKernel kernel) {
  switch (kernel) {
    case FitnessKernel::kPortable:
      return true;
    case FitnessKernel::kAvx2: {
#if defined(__x86_64__)
      // libgcc's (and compiler-rt's) check includes the OS's XSAVE support for YMM.
      static const bool supported = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
      }();
      return supported;
#else
      return false;
#endif
    }
  }
  return false;
}

FitnessKernel best_fitness_kernel() {
  return fitness_kernel_supported(FitnessKernel::kAvx2) ? FitnessKernel::kAvx2
                                                        : FitnessKernel::kPortable;
}

std::string to_string(FitnessKernel kernel) {
  switch (kernel) {
    case FitnessKernel::kPortable:
      return "portable";
    case FitnessKernel::kAvx2:
      return "avx2";
  }
  return "unknown";
}

}  // namespace psoloc
