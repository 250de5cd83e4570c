#pragma once
// A periodic DEM sample as a material point, the interface an FE^2 macro model calls at every
// integration point (in memory, no files or strings on the way).
//
// Conventions: continuum ones, as on the finite-element side -- strains and stresses are
// tension-positive; an increment is a displacement-gradient increment dG (the cell goes from
// H_committed to (I + dG) H_committed, linearly in time); the stress is the Cauchy
// (Love-Weber) stress at the end of the increment. Tangents are 6x6 in Voigt order
// (11, 22, 33, 23, 13, 12) with engineering shear strains: dsigma_v = C deps_v.
//
// Every apply() starts from the committed state (a Newton iteration always restarts from the last
// converged state); commit() keeps the trial state, rollback() drops it. save/load (HDF5 file or
// byte buffer) store the committed state and the scene, so that a restored point continues
// bit-identically.
#include "../system.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem::dem::io
{
  class Hdf5File;
}

namespace fe2dem::dem::rve
{
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  /// Voigt vector of a symmetric tensor; `engineering` doubles the shear entries (strains).
  Vector6 to_voigt(const Mat3 &t, bool engineering);
  Mat3 from_voigt(const Vector6 &v, bool engineering);

  /// What a periodic sample needs besides its state: the contact law and the run settings.
  struct RveScene
  {
    ContactParameters pair_contact;
    SimulationSettings settings;

    /// The scene of a (prepared) system: its law, its settings with the skin it chose.
    static RveScene of(const System &system) { return {system.pair_contact(), system.settings()}; }
  };

  /// How apply() drives the cell.
  struct LoadSettings
  {
    /// Steps over which the increment is applied; with strain_rate > 0 it is derived instead
    /// (steps = max(min_steps, |dG|_max / (strain_rate dt))).
    std::uint64_t steps = 1000;
    double strain_rate = 0;       ///< [1/s]
    std::uint64_t min_steps = 10; ///< with strain_rate
    /// Steps with the final cell held, after the increment; they let the servo of the
    /// stress-controlled components catch up (with its automatic gain it lags by some 200 steps
    /// at dt = tc/50: 14 % of the axial stress change at the end of a 400-step uniaxial-stress
    /// increment, 3 % after 400 held steps; rve_test.cc).
    std::uint64_t relax_steps = 0;
    /// Mixed control: components held at target_stress (tension positive) by the cell servo
    /// instead of following dG (symmetric pattern). E.g. uniaxial stress along x: 22 and 33
    /// (and the shears) stress-controlled at 0.
    Eigen::Matrix<bool, 3, 3> stress_controlled = Eigen::Matrix<bool, 3, 3>::Constant(false);
    Mat3 target_stress = Mat3::Zero();

    /// Uniaxial stress along `axis`: its strain follows dG; the other two normal stresses are
    /// held at `lateral` (tension positive: a confining pressure p is -p) and the shears at 0.
    static LoadSettings uniaxial_stress(int axis, double lateral, std::uint64_t steps,
                                        std::uint64_t relax_steps = 0);
  };

  enum class TangentMethod
  {
    contact_network, ///< (a) affine stiffness of the contact network: sum k n(x)d(x)n(x)d / V
    /// (b) short strain-controlled runs from the committed state: forward differences against a
    /// run without strain over the same steps (7 runs; the committed state's own residual
    /// motion cancels), or central ones (12)
    perturbation
  };

  struct TangentSettings
  {
    double strain = 1e-5;      ///< (b) perturbation size
    std::uint64_t steps = 200; ///< (b) steps of each perturbation run
    bool central = false;      ///< (b) +/- perturbations (12 runs) instead of forward (6)
    /// (b) the Voigt columns to measure, one run (two central) each; the others are 0. A
    /// plane-strain point needs 11, 22 and 12 only: 4 runs instead of 7.
    std::array<bool, 6> columns = {{true, true, true, true, true, true}};
  };

  /// Internal variables a macro model can show, of the trial state (or the committed one after
  /// commit/rollback). Measured by a force evaluation of that state (on a copy: the point's state
  /// stays bit-exact); the springs of sliding contacts then see the end-of-step velocities, so the
  /// energies differ from the last step's own tally by some 1e-8 (relative).
  struct InternalVariables
  {
    double coordination = 0; ///< contacts per particle
    double solid_fraction = 0;
    double contacts = 0;        ///< touching particle pairs
    double broken_fraction = 0; ///< contacts broken since the preparation / contacts then
    double stored_energy = 0;   ///< elastic energy density [J/m^3]
    /// Plastic + friction + viscous + background, since the prepared sample [J/m^3]; NaN
    /// unless the scene tracks energy.
    double dissipated_energy = 0;
    /// Damage: 1 - (current contact-network stiffness / the prepared sample's), trace norm.
    double damage = 0;
    double kc = 0; ///< the particle adhesion in force [N/m]

    static std::vector<std::string> names();
    std::vector<double> values() const;
  };

  class MaterialPoint
  {
  public:
    /// From a prepared periodic sample (see preparation.h); the state must be periodic.
    MaterialPoint(const RveScene &scene, const SystemState &prepared);

    /// Applies dG from the committed state and returns the stress at the end (tension positive).
    /// Throws SimulationDiverged (the point stays at its committed state) if the run blows up.
    Mat3 apply(const Mat3 &displacement_gradient_increment, const LoadSettings &settings);

    /// Stress of the current (trial or committed) state, tension positive: the symmetric part of
    /// the Love-Weber stress (its skew part vanishes in equilibrium).
    Mat3 stress() const;
    /// Tangent of the committed state, where the next apply() starts (the trial state is kept).
    Matrix6 tangent(TangentMethod method, const TangentSettings &settings = {});

    void commit();
    void rollback();
    /// Healing: the particle adhesion of all contacts, existing and new, becomes kc (trial state;
    /// kept by commit()).
    void set_adhesion(double kc);

    InternalVariables internal_variables() const;

    /// Committed state and scene.
    void save(const std::string &path) const;
    static MaterialPoint load(const std::string &path);
    std::vector<char> to_bytes() const;
    static MaterialPoint from_bytes(const std::vector<char> &bytes);

    const System &system() const { return system_; }
    const RveScene &scene() const { return scene_; }
    /// Displacement gradient of the current state relative to the prepared sample.
    Mat3 strain_from_start() const;

  private:
    /// Values of the prepared sample that the internal variables are measured against.
    struct Reference
    {
      Mat3 cell = Mat3::Identity();
      double contacts = 0;
      double broken_contacts = 0; ///< the engine's count of opened contacts then
      double stiffness = 0;       ///< trace of the Voigt contact-network stiffness
    };
    MaterialPoint(const RveScene &scene, const SystemState &committed, double committed_kc,
                  const Reference &reference);
    void write(io::Hdf5File &file) const;
    static MaterialPoint read(const io::Hdf5File &file);

    RveScene scene_;
    System system_;
    SystemState committed_;
    double committed_kc_;
    Reference reference_;
  };
} // namespace fe2dem::dem::rve
