#pragma once
// Damage indicators of a loaded sample: stiffness loss (tangent against initial axial stiffness)
// and broken-contact rate, both measured over fixed strain increments so that they can trigger
// healing before the peak; and where contacts were lost (the localisation profile).
#include "../system.h"

#include <cstdint>
#include <vector>

namespace fe2dem::dem::protocols
{
  /// Fed after each step with the strain and stress in the loading sense (both growing from 0
  /// as the sample is loaded: for tension pass -eps and -sigma) and the broken-contact count;
  /// updates its indicators once the strain has advanced by `window` since the last update.
  class DamageMonitor
  {
  public:
    /// initial_window: strain over which the initial stiffness C1 is taken (from the start).
    DamageMonitor(double window, double initial_window)
        : window_(window)
        , initial_(initial_window)
    {
    }

    void update(double strain, double stress, std::uint64_t broken, std::size_t contacts);

    /// 1 - (d sigma / d eps) / C1 over the last window (0 until C1 is known).
    double stiffness_loss() const { return stiffness_loss_; }
    /// Broken contacts per contact per unit strain over the last window.
    double broken_rate() const { return broken_rate_; }
    double initial_stiffness() const { return c1_; }

  private:
    double window_, initial_;
    bool started_ = false;
    double eps0_ = 0, sig0_ = 0, eps_ = 0, sig_ = 0, c1_ = 0;
    std::uint64_t broken_ = 0;
    double stiffness_loss_ = 0, broken_rate_ = 0;
  };

  /// The sample's extent along `axis`: between the walls of that axis (the box's faces where
  /// there is none).
  struct Span
  {
    double lower, upper;
    /// Position as a fraction of the extent.
    double fraction(double x) const { return (x - lower) / (upper - lower); }
  };
  Span sample_span(const System &system, int axis);

  /// Touching particle pairs as sorted keys i * 2^32 + j.
  std::vector<std::uint64_t> touching_pairs(const System &system);

  /// Pairs of `before` not touching now, histogrammed by their midpoint's position along `axis`
  /// between the lower and upper wall of that axis (bins of equal width): the localisation
  /// profile of the failure.
  std::vector<std::size_t> lost_contact_profile(const System &system,
                                                const std::vector<std::uint64_t> &before, int axis,
                                                int bins);
} // namespace fe2dem::dem::protocols
