#pragma once
// A DEM system: spheres, walls or a periodic cell, the contact laws, the neighbour lists, and one
// velocity-Verlet step. It holds no file or parameter-format knowledge; scenes are assembled by
// the caller.
#include "contact_parameters.h"
#include "contact_table.h"
#include "contact_tally.h"
#include "energy_ledger.h"
#include "force_kernels.h"
#include "neighbour_list.h"
#include "particles.h"
#include "stability.h"
#include "walls.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace fe2dem::dem
{
  struct SimulationSettings
  {
    double time_step = 0;               ///< [s]
    Vec3 gravity = Vec3::Zero();        ///< [m/s^2]
    double background_damping = 0;      ///< gamma_b [kg/s]: f_i -= gamma_b v_i
    double background_spin_damping = 0; ///< gamma_br [kg/s]: q_i -= gamma_br a_i^2 w_i
    double skin = 0;                    ///< neighbour-list skin [m]
    bool track_energy = false;          ///< keep the dissipation ledger (every step measured)
    /// Keep a kc per particle contact, so that healing can be local (heal_pairs); off, the
    /// adhesion is one value and costs no memory or time per contact.
    bool local_adhesion = false;
    /// Threads over the pair loop (pair_threads.h): for one large system; results do not
    /// depend on it (the energies only to round-off against one thread).
    int threads = 1;
  };

  /// Thrown when the state stops being finite or a particle runs away; the system has been
  /// restored to its last good state.
  struct SimulationDiverged : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  /// Everything that evolves in time: saved, restored, and checkpointed as one piece.
  struct SystemState
  {
    Particles particles;
    std::vector<double> wall_position, wall_start_position, wall_start_time, wall_velocity,
        wall_normal_force;
    bool periodic = false;
    Mat3 cell = Mat3::Zero();              ///< periodic cell's edge vectors H
    Mat3 velocity_gradient = Mat3::Zero(); ///< its L of the last step
    Mat3 contact_moment = Mat3::Zero();    ///< sum f (x) d of the last measured step (cell servo)
    NeighbourList neighbours;
    EnergyLedger ledger;
    double time = 0;
    std::uint64_t step = 0;
    std::uint64_t broken_contacts = 0; ///< contacts that opened since the start
    /// The Protocol stage that last ran on this state ("none": none did; "unknown": a file from
    /// before stages were recorded), so that a restart can check the order of its stages.
    std::string protocol_stage = "none";
  };

  class System
  {
  public:
    /// Validates the scene (parameters, time step against the contact time, particles inside the
    /// walls) and computes the initial forces.
    /// `pair_laws`: the law of each pair of particle materials (species), or one law for all.
    System(Particles particles, const Box &box, std::vector<Wall> walls,
           const ContactTable &pair_laws, const SimulationSettings &settings);
    /// A periodic scene: particles (unwrapped positions, fluctuation velocities) in `cell`, which
    /// then deforms as its control says.
    System(Particles particles, const PeriodicCell &cell, const ContactTable &pair_laws,
           const SimulationSettings &settings);
    System(Particles particles, const Box &box, std::vector<Wall> walls,
           const ContactParameters &pair_contact, const SimulationSettings &settings)
        : System(std::move(particles), box, std::move(walls), ContactTable(pair_contact), settings)
    {
    }
    System(Particles particles, const PeriodicCell &cell, const ContactParameters &pair_contact,
           const SimulationSettings &settings)
        : System(std::move(particles), cell, ContactTable(pair_contact), settings)
    {
    }

    /// One velocity-Verlet step. With `measure` (always when tracking energy) the contact tally
    /// of the step is kept for observe().
    void step(bool measure);

    const Particles &particles() const { return particles_; }
    Particles &particles() { return particles_; }
    const std::vector<Wall> &walls() const { return walls_; }
    std::vector<Wall> &walls() { return walls_; }
    const Box &box() const { return box_; }
    bool periodic() const { return periodic_; }
    /// The periodic cell (periodic scenes only); its control may be changed between steps.
    const PeriodicCell &cell() const { return cell_; }
    PeriodicCell &cell() { return cell_; }
    /// Sample volume: the box between the walls, or the periodic cell.
    double volume() const;
    /// Love-Weber stress of the last measured step (compression positive) [Pa]: contact part
    /// from the tally, kinetic part from the (fluctuation) velocities now.
    Mat3 stress() const;
    /// The law of particle pairs of material 0 (in a scene of one law: of all pairs).
    const ContactParameters &pair_contact() const { return pair_laws_.law(0, 0); }
    /// The law of every pair of materials.
    const ContactTable &pair_laws() const { return pair_laws_; }
    const SimulationSettings &settings() const { return settings_; }
    const ContactTime &contact_time() const { return contact_time_; }
    const std::string &time_step_warning() const { return dt_warning_; }
    const NeighbourList &neighbours() const { return neighbours_; }
    const EnergyLedger &ledger() const { return ledger_; }
    const ContactTally &last_tally() const { return tally_; }
    const std::vector<std::uint32_t> &contacts_per_particle() const { return contacts_of_; }
    double time() const { return time_; }
    std::uint64_t step_count() const { return step_; }
    std::uint64_t broken_contacts() const { return broken_; }
    /// The Protocol stage running or last run (SystemState::protocol_stage), set by the stage.
    const std::string &protocol_stage() const { return protocol_stage_; }
    void set_protocol_stage(const std::string &stage) { protocol_stage_ = stage; }

    /// Changes the particle-particle adhesion kc of all contacts, existing and new (healing); the
    /// history is kept. Effects stay those chosen at construction. With species, of the pairs
    /// of materials without a law of their own (ContactTable::set): the others keep theirs.
    void set_pair_adhesion(double kc);
    /// Replaces the laws of the pairs of materials (same materials; the effects stay those chosen
    /// at construction: a law may switch a mode off, e.g. friction while unloading, not on).
    void set_pair_laws(const ContactTable &laws);
    /// Local healing (needs SimulationSettings::local_adhesion): listed pair c gets adhesion kc
    /// where selected[c] (a flag per pair of neighbours().pairs), and its broken flag is reset.
    /// Returns the number of pairs changed.
    std::size_t heal_pairs(double kc, const std::vector<std::uint8_t> &selected);
    /// Changes the particle-particle sliding friction mu of every pair of materials that has a
    /// sliding spring (e.g. frictionless while a stage unloads; set_pair_laws restores a table);
    /// mu > 0 needs the sliding mode in the scene (its kernel is chosen at construction).
    void set_pair_sliding_friction(double mu);
    /// Changes the adhesion kc of wall w (e.g. the loading walls that pull the end layers in
    /// tension) for its existing and new contacts; the time-step check is redone.
    void set_wall_adhesion(std::size_t w, double kc);

    /// Re-evaluates forces (without advancing springs), e.g. after a change of parameters.
    void evaluate_forces(bool measure);

    SystemState state() const;
    /// Continues exactly from a state saved with the same scene; throws on a size mismatch.
    /// With `adapt_effects`, a state saved with other effects is accepted: springs of
    /// modes this scene adds start at zero, dropped ones are discarded; plasticity may be dropped,
    /// not added.
    void restore(const SystemState &saved, bool adapt_effects = false);

    /// Steps between the internal snapshots a diverging run falls back to (1000 at the start);
    /// 0 keeps none, for an owner that keeps its own last good state (an FE2 material point:
    /// one copy of the state fewer per RVE). A divergence then leaves the state to its owner.
    void set_good_state_interval(std::uint64_t steps);

  private:
    void compute_forces(double dt, bool measure);
    void check_divergence(double max_displacement);
    void select_kernels();
    void start();
    void deform_cell(double dt);
    void update_contact_time();
    void update_new_pair_kc();
    void set_local_adhesion_of_unset_pairs(double kc);
    void set_local_adhesion_of_all_pairs();
    /// Rebuilds the neighbour lists (and so the threads' entries per particle).
    void build_lists();

    Particles particles_;
    Box box_;
    std::vector<Wall> walls_;
    ContactTable pair_laws_;
    std::vector<KernelLaw> pair_kernel_laws_;              ///< as the pair kernels read them
    bool avx2_kernels_ = false;                            ///< the kernels' encoding (kernel_isa.h)
    bool pair_lanes_ = false; ///< four pairs at a time where the law allows (pair_lanes.h)
    std::vector<std::vector<KernelLaw>> wall_kernel_laws_; ///< per wall
    SimulationSettings settings_;
    bool periodic_ = false;
    PeriodicCell cell_;
    ContactTime contact_time_;
    std::string dt_warning_;
    double mean_radius_ = 0;
    /// of the particles, read at every step (the divergence check, the cell's rebuild bound)
    double min_radius_ = 0, max_radius_ = 0;
    /// The particles' inverse radii (the force loop's curvatures) and the radii's mean, min and
    /// max, whenever the particles are set.
    void cache_radius_data();

    NeighbourList neighbours_;
    PairKernel pair_kernel_ = nullptr, pair_kernel_measure_ = nullptr;
    std::vector<WallKernel> wall_kernels_, wall_kernels_measure_;
    ContactTally tally_;
    PairThreads pair_threads_;
    std::vector<std::uint32_t> contacts_of_;
    EnergyLedger ledger_;
    double time_ = 0;
    std::uint64_t step_ = 0;
    std::uint64_t broken_ = 0;
    std::string protocol_stage_ = "none";
    std::uint64_t good_state_interval_ = 1000;
    SystemState last_good_;
    std::vector<double> wall_force_before_; ///< wall forces at the step's start (energy ledger)
  };
} // namespace fe2dem::dem
