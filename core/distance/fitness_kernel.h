#pragma once

// FitnessKernel: which implementation runs DistanceField::transformed_sum (the
// fitness hot loop). Both give bit-identical sums (same per-lane float operations in
// the same order, no FMA contraction, one fixed lane reduction), so the choice only
// changes the speed. The build targets baseline x86-64 (SSE2); the AVX2 kernel is
// compiled with a function target attribute and chosen at run time when the CPU (and
// the OS, for the YMM state) supports it. Non-x86 builds have the portable one only.

#include <string>

namespace psoloc {

enum class FitnessKernel {
  kPortable,  // 4 lanes, GCC/Clang vector extensions (SSE2 on x86-64, NEON on ARM)
  kAvx2,      // 8 lanes, x86-64 with AVX2 only
};

// Whether this build and this CPU can run `kernel`.
bool fitness_kernel_supported(FitnessKernel kernel);
// The fastest supported kernel; the CPU is queried once per process.
FitnessKernel best_fitness_kernel();
std::string to_string(FitnessKernel kernel);  // "portable", "avx2"

}  // namespace psoloc
