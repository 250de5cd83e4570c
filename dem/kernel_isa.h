#pragma once
// The instruction encoding the force kernels (and the half kicks, kicks.h) run: x86-64's
// baseline (SSE2) or AVX2, chosen where a System selects its kernels. The two perform the same
// IEEE operations in the same order: AVX2's three-operand forms save the register copies that
// SSE2's two-operand ones need (a fifth of the pair loop's instructions), and FMA stays off, so
// that no product and sum are fused into one rounding. Results are the same bit for bit
// (tests/dem/kernel_isa_test.cc). Only the loops are compiled twice (a target attribute, not a
// second unit built with -mavx2, whose inline functions the linker could hand to the baseline
// code); flattened, because GCC does not inline functions of the default target (Eigen's, the
// law's helpers) into one of another target on its own (calls per contact: +10 % instructions).

#if defined(__x86_64__) && defined(__GNUC__)
#define FE2DEM_AVX2_TARGET __attribute__((target("avx2"), flatten))
#else
#define FE2DEM_AVX2_TARGET
#endif

namespace fe2dem::dem
{
  /// True where the force kernels run their AVX2 encoding: the CPU has AVX2 and
  /// use_baseline_kernels has not asked otherwise.
  bool avx2_kernels();

  /// Makes the Systems that select their kernels from now on run the baseline encoding (or AVX2
  /// again, where the CPU has it): for tests and benchmarks that compare the two.
  void use_baseline_kernels(bool baseline);

  /// True where the pair loop evaluates the laws that pair_lanes.h covers four pairs at a time
  /// (the default), false after use_one_pair_loop(true): for the tests and benchmarks that
  /// compare the two (the same results bit for bit).
  bool pair_lanes();
  void use_one_pair_loop(bool one_pair);
} // namespace fe2dem::dem
