#include "damage.h"

#include <algorithm>
#include <cmath>

namespace fe2dem::dem::protocols
{
  void DamageMonitor::update(double strain, double stress, std::uint64_t broken,
                             std::size_t contacts)
  {
    const double e = strain, s = stress;
    if (!started_)
    {
      started_ = true;
      eps0_ = eps_ = e;
      sig0_ = sig_ = s;
      broken_ = broken;
      return;
    }
    if (c1_ == 0 && e - eps0_ >= initial_)
      c1_ = (s - sig0_) / (e - eps0_);
    if (e - eps_ < window_)
      return;
    const double tangent = (s - sig_) / (e - eps_);
    if (c1_ > 0)
      stiffness_loss_ = 1.0 - tangent / c1_;
    broken_rate_ = contacts > 0 ? double(broken - broken_) / double(contacts) / (e - eps_) : 0.0;
    eps_ = e;
    sig_ = s;
    broken_ = broken;
  }

  std::vector<std::uint64_t> touching_pairs(const System &system)
  {
    const PairList &p = system.neighbours().pairs;
    std::vector<std::uint64_t> keys;
    for (std::size_t c = 0; c < p.size(); ++c)
      if (p.history.touching[c])
        keys.push_back((std::uint64_t(p.i[c]) << 32) | p.j[c]);
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  Span sample_span(const System &system, int axis)
  {
    Span s{system.box().lower[axis], system.box().upper[axis]};
    for (const Wall &w : system.walls())
      if (w.axis == axis)
        (w.side > 0 ? s.lower : s.upper) = w.position;
    return s;
  }

  std::vector<std::size_t> lost_contact_profile(const System &system,
                                                const std::vector<std::uint64_t> &before, int axis,
                                                int bins)
  {
    const std::vector<std::uint64_t> now = touching_pairs(system);
    const Span span = sample_span(system, axis);
    std::vector<std::size_t> profile(bins, 0);
    const Particles &P = system.particles();
    for (std::uint64_t key : before)
      if (!std::binary_search(now.begin(), now.end(), key))
      {
        const std::uint32_t i = key >> 32, j = key & 0xffffffffu;
        const double mid = 0.5 * (P.position[i][axis] + P.position[j][axis]);
        const int b = std::clamp(int(span.fraction(mid) * bins), 0, bins - 1);
        ++profile[b];
      }
    return profile;
  }
} // namespace fe2dem::dem::protocols
