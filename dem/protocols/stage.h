#pragma once
// The common ground of the study's protocols (sintering, relaxation, uniaxial loading with
// healing): what a stage reports, who records it, and when a packing counts as static.
#include "../observables.h"
#include "../system.h"

#include <cstdint>
#include <limits>
#include <string>

namespace fe2dem::dem::protocols
{
  /// A packing is static when its kinetic energy (translation + rotation) is negligible against
  /// the elastic energy it stores: (K + R) < energy_ratio * (stored normal + spring energy), and
  /// every stress-controlled wall carries its target stress within stress_tolerance (relative),
  /// as does every stress-controlled component of a periodic cell (relative to the largest
  /// controlled target, since off-diagonal targets are often zero).
  /// Checked every check_interval steps; a stage gives up after max_steps (not converged).
  struct StaticCriterion
  {
    double energy_ratio = 1e-5;
    double stress_tolerance = 0.02;
    std::uint64_t check_interval = 200;
    std::uint64_t max_steps = 1000000;
  };

  /// Whether o (a measured step of system) meets the criterion; `why` says what is missing.
  bool is_static(const System &system, const Observables &o, const StaticCriterion &c,
                 std::string *why = nullptr);

  /// Stress a wall carries: its normal force over its current area (compression positive).
  double wall_stress(const System &system, const Wall &wall);

  /// One recorded state of a stage.
  struct StageRow
  {
    const char *stage = "";
    double strain = std::numeric_limits<double>::quiet_NaN(); ///< axial, uniaxial stages only
    double pair_kc = 0;                                         ///< adhesion in force now
  };

  /// Receives rows (after measured steps) and snapshot requests; the app writes them to files.
  class Recorder
  {
  public:
    virtual ~Recorder() = default;
    virtual void row(const System &system, const Observables &o, const StageRow &r) = 0;
    virtual void snapshot(const System &, const StageRow &) {}
    /// The uniaxial stage asks for a saved state at chosen strains (healing branches from it).
    virtual void save_state(const System &, const StageRow &) {}
  };

  struct StageOutcome
  {
    std::uint64_t steps = 0;
    bool converged = false; ///< static criterion met / end strain reached
    Observables last;
  };

  /// Steps until the static criterion holds (or max_steps), recording a row every
  /// output_interval steps (0: first and last only) and at the end.
  StageOutcome run_until_static(System &system, const StaticCriterion &c, const StageRow &info,
                                std::uint64_t output_interval, Recorder *recorder);

  /// Puts every wall under stress control at `pressure` from now on.
  void servo_all_walls(System &system, double pressure);
} // namespace fe2dem::dem::protocols
