#include "kernel_isa.h"

#include <atomic>

namespace fe2dem::dem
{
  namespace
  {
    std::atomic<bool> baseline_asked{false};
    std::atomic<bool> one_pair_asked{false};

    bool cpu_has_avx2()
    {
#if defined(__x86_64__) && defined(__GNUC__)
      return __builtin_cpu_supports("avx2");
#else
      return false;
#endif
    }
  } // namespace

  bool avx2_kernels()
  {
    static const bool has_avx2 = cpu_has_avx2();
    return has_avx2 && !baseline_asked;
  }

  void use_baseline_kernels(bool baseline)
  {
    baseline_asked = baseline;
  }

  bool pair_lanes()
  {
    return !one_pair_asked;
  }

  void use_one_pair_loop(bool one_pair)
  {
    one_pair_asked = one_pair;
  }
} // namespace fe2dem::dem
