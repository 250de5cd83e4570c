#pragma once
// Adaptive FE², frozen points: the strain range in which a point's response is known well enough
// to be predicted without running its DEM sample, and the prediction.
//
// The range is built from the point's DEM-evaluated, converged states (strain, stress). A linear
// model, stiffness learned along them (Powell's symmetric Broyden update from the point's tangent
// at its first state), predicts each new DEM state from the one before; a state it predicts
// within the tolerance (relative stress error) joins the range, one it does not starts a new one. A
// range is *trusted* once it holds a reversal (of at least 10x the widening below: large enough for
// a 10 % stiffness change to show) the model predicted (the point answered an unloading as it
// answered the loading: elastic both ways), or when it began at a reversal the model did not
// predict (an inelastic point's unloading branch, whose states the range then holds). Along a
// monotonic path the model only shows that the curve is smooth, not that it is reversible: a
// plastic or damaging point unloads stiffer than it loads, so a range of loading states alone is
// never trusted.
//
// A trial strain inside a trusted range (the box of its states' strain components, widened by
// tolerance x |stress| / |stiffness|: a strain change whose stress error stays within the
// tolerance whatever the true stiffness between zero and the model's) is answered by the model
// from the last DEM state. docs/fe2.md, "Adaptive FE²", states the rule and measures it.
//
// Unloading branches followed on (Extrapolate unloading): a point that unloads monotonically
// (the far field of a component whose crack opens) never returns into strains it traversed. A
// range whose model predicted its last two or more increments, all of them unloading (stress :
// increment < 0, the strain moving against the stress, as the elastic release of a damaged or
// plastic point does), is trusted too, and answers beyond its states in the direction of its last
// increment, as far again as the range reaches, while the model's stress keeps falling. The
// frozen point's DEM check (at least every Maximum frozen steps) then tests the extrapolation.
#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>
#include <cmath>
#include <iosfwd>

namespace fe2dem::coupling
{
  /// Material/RVE/Adaptivity.
  struct AdaptivitySettings
  {
    bool enabled = false;
    /// Relative stress error |sigma - predicted| / |sigma| allowed of the linear model: steers
    /// which states join a range (and so which points freeze).
    double tolerance = 1e-2;
    /// A frozen point runs its DEM sample (the accumulated strain applied for real) at least
    /// every this many converged steps.
    unsigned int max_frozen_steps = 10;
    /// Frozen points answer also beyond a trusted unloading branch (see above).
    bool extrapolate_unloading = false;
    /// Shared points: the points of one sample share one RVE while it answers them within
    /// the tolerance (coupling/shared_points.h).
    bool sharing = false;
  };

  /// The largest magnitude of a strain's components: the adaptive modes' distance of strains.
  template <int dim>
  double largest_component(const dealii::SymmetricTensor<2, dim> &e)
  {
    double largest = 0;
    for (unsigned int k = 0; k < e.n_independent_components; ++k)
      largest = std::max(largest, std::abs(e.access_raw_entry(k)));
    return largest;
  }

  template <int dim>
  class ElasticRange
  {
  public:
    using Strain = dealii::SymmetricTensor<2, dim>;
    using Stress = dealii::SymmetricTensor<2, dim>;
    using Stiffness = dealii::SymmetricTensor<4, dim>;

    /// A DEM-evaluated converged state: its strain, stress and the point's tangent there (the
    /// model's first stiffness if this is the first state). Returns the relative error of the
    /// model's prediction of this state (0 for the first state).
    double observe(const Strain &strain, const Stress &stress, const Stiffness &tangent,
                   double tolerance);

    /// Forget every state (the point's response changed, e.g. it healed).
    void close() { *this = ElasticRange(); }

    /// Whether @p strain lies in the trusted range (@p extrapolate: or on beyond an unloading
    /// branch).
    bool covers(const Strain &strain, bool extrapolate = false) const;

    /// The model's stress at @p strain, from the last DEM state.
    Stress predict(const Strain &strain) const { return stress + stiffness * (strain - last); }
    const Stiffness &model_stiffness() const { return stiffness; }
    bool trusted() const { return is_trusted; }

    void save(std::ostream &out) const;
    void load(std::istream &in);

  private:
    void start(const Strain &strain, const Stress &stress, const Stiffness &tangent,
               bool at_reversal, double tolerance);

    /// Whether the range is an unloading branch the model followed: its last increments
    /// (at least two) were all predicted and unloading.
    bool unloads() const { return unloading_increments >= 2; }

    bool is_open = false, is_trusted = false;
    unsigned int unloading_increments = 0; ///< predicted and unloading, in a row (at most 2 kept)
    Strain lower, upper;                   ///< box of the range's strains, componentwise
    double slack = 0;                      ///< its widening, per component
    Strain last, step;   ///< strain of the last DEM state and the increment that reached it
    Stress stress;       ///< stress of the last DEM state
    Stiffness stiffness; ///< the model's
  };
} // namespace fe2dem::coupling
