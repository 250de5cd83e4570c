#include "system.h"

#include "kernel_isa.h"
#include "kicks.h"
#include "observables.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fe2dem::dem
{
  namespace
  {
    std::vector<Effects> wall_effects(const std::vector<Wall> &walls, std::size_t materials)
    {
      std::vector<Effects> e;
      for (const Wall &w : walls)
        e.push_back(effects_of_any(w.laws(materials), false));
      return e;
    }

    void check_inside_walls(const Particles &P, const std::vector<Wall> &walls)
    {
      for (const Wall &w : walls)
        for (std::size_t i = 0; i < P.size(); ++i)
          if (w.side * (P.position[i][w.axis] - w.position) <= 0)
          {
            std::ostringstream s;
            s << "particle " << i << " (centre " << P.position[i].transpose()
              << ") lies behind wall " << w.name() << " at " << w.position
              << "; move the wall or the particle so that every centre is inside the box";
            throw std::invalid_argument(s.str());
          }
    }
  } // namespace

  System::System(Particles particles, const Box &box, std::vector<Wall> walls,
                 const ContactTable &pair_laws, const SimulationSettings &settings)
      : particles_(std::move(particles))
      , box_(box)
      , walls_(std::move(walls))
      , pair_laws_(pair_laws)
      , settings_(settings)
  {
    check_inside_walls(particles_, walls_);
    start();
  }

  System::System(Particles particles, const PeriodicCell &cell, const ContactTable &pair_laws,
                 const SimulationSettings &settings)
      : particles_(std::move(particles))
      , pair_laws_(pair_laws)
      , settings_(settings)
      , periodic_(true)
      , cell_(cell)
  {
    cell_.control.check();
    start();
  }

  /// What both kinds of scene check and set up once the geometry is known.
  void System::start()
  {
    if (particles_.size() == 0)
      throw std::invalid_argument("the scene has no particles");
    for (std::size_t i = 0; i < particles_.size(); ++i)
      if (!(particles_.radius[i] > 0 && particles_.mass[i] > 0 &&
            std::isfinite(particles_.inv_mass[i]) && std::isfinite(particles_.inv_inertia[i])))
      {
        std::ostringstream s;
        s << "particle " << i << " has radius " << particles_.radius[i] << " m and mass "
          << particles_.mass[i] << " kg: every particle needs a radius > 0 and a density > 0";
        throw std::invalid_argument(s.str());
      }
    pair_laws_.check("particle contact");
    const std::size_t materials = pair_laws_.materials();
    for (const Wall &w : walls_)
    {
      if (w.material_contact.size() > materials)
        throw std::invalid_argument(
            "wall " + w.name() + " has laws for " + std::to_string(w.material_contact.size()) +
            " materials, the particle pairs for " + std::to_string(materials) +
            " (give the pairs a table of as many materials)");
      const std::string where = "wall " + w.name();
      for (const ContactParameters &law : w.laws(materials))
        law.check(where.c_str());
      check_same_normal_kind(w.laws(materials), where.c_str(), "its laws for the materials");
    }
    if (materials > 1)
      for (std::size_t i = 0; i < particles_.size(); ++i)
        if (particles_.material[i] >= materials)
          throw std::invalid_argument("particle " + std::to_string(i) + " is of material " +
                                      std::to_string(particles_.material[i]) +
                                      ", but the contact laws are given for materials 0 to " +
                                      std::to_string(materials - 1));
    if (!(settings_.time_step > 0))
      throw std::invalid_argument("the time step must be > 0");
    if (settings_.threads < 1)
      throw std::invalid_argument("the thread count of the pair loop must be >= 1");
    pair_threads_.threads = settings_.threads;
    contact_time_ = shortest_contact_time(particles_, pair_laws_, walls_);
    dt_warning_ = check_time_step(settings_.time_step, contact_time_);
    cache_radius_data();
    if (settings_.skin <= 0)
      settings_.skin = 0.1 * particles_.min_radius();

    if (settings_.local_adhesion && !pair_contact().plastic())
      throw std::invalid_argument("local adhesion needs the plastic normal law (k1 < k2 and "
                                  "phi_f > 0)");
    neighbours_.init(settings_.skin, pair_laws_.effects(settings_.local_adhesion),
                     wall_effects(walls_, materials));
    neighbours_.pairs.history.new_kc = pair_contact().kc;
    update_new_pair_kc();
    build_lists();
    select_kernels();
    contacts_of_.assign(particles_.size(), 0);
    evaluate_forces(true);
    if (settings_.track_energy)
      start_energy_tracking(*this, ledger_);
    last_good_ = state();
  }

  void System::cache_radius_data()
  {
    particles_.derive_inverse_radii();
    mean_radius_ = particles_.mean_radius();
    min_radius_ = particles_.min_radius();
    max_radius_ = particles_.max_radius();
  }

  double System::volume() const
  {
    return periodic_ ? cell_.volume() : box_.volume(walls_);
  }

  Mat3 System::stress() const
  {
    const Particles &P = particles_;
    Mat3 m = tally_.moment;
    for (std::size_t i = 0; i < P.size(); ++i)
      m += P.mass[i] * P.velocity[i] * P.velocity[i].transpose();
    return m / volume();
  }

  /// The kernels for the effects chosen at construction, with the species lookup where the laws
  /// differ between materials; redone when laws change.
  void System::select_kernels()
  {
    update_new_pair_kc();
    avx2_kernels_ = avx2_kernels();
    pair_lanes_ = pair_lanes();
    const Effects pair_effects = neighbours_.pairs.history.effects;
    pair_kernel_laws_ = kernel_laws(pair_laws_.laws(), pair_effects);
    const bool species = pair_kernel_laws_.size() > 1;
    pair_kernel_ = select_pair_kernel(pair_effects, false, periodic_, species);
    pair_kernel_measure_ = select_pair_kernel(pair_effects, true, periodic_, species);
    wall_kernels_.clear();
    wall_kernels_measure_.clear();
    wall_kernel_laws_.clear();
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
      const Effects &effects = neighbours_.walls[w].history.effects;
      wall_kernel_laws_.push_back(kernel_laws(walls_[w].laws(pair_laws_.materials()), effects));
      const bool wall_species = wall_kernel_laws_.back().size() > 1;
      wall_kernels_.push_back(select_wall_kernel(effects, false, wall_species));
      wall_kernels_measure_.push_back(select_wall_kernel(effects, true, wall_species));
    }
  }

  /// With local adhesion and a law per pair of materials, a pair entering the neighbour list
  /// takes its materials' kc (the one-law scene: history.new_kc).
  void System::update_new_pair_kc()
  {
    NeighbourList &nl = neighbours_;
    nl.new_pair_kc.clear();
    nl.materials = pair_laws_.materials();
    if (nl.pairs.history.effects.local_adhesion && !pair_laws_.uniform())
      for (const ContactParameters &p : pair_laws_.laws())
        nl.new_pair_kc.push_back(p.kc);
  }

  void System::build_lists()
  {
    if (periodic_)
      neighbours_.build(particles_, cell_);
    else
      neighbours_.build(particles_, walls_);
    pair_threads_.lists_current = false;
  }

  void System::set_pair_laws(const ContactTable &laws)
  {
    if (laws.materials() != pair_laws_.materials())
      throw std::invalid_argument("set_pair_laws: the table is for " +
                                  std::to_string(laws.materials()) + " materials, the scene has " +
                                  std::to_string(pair_laws_.materials()));
    laws.check("particle contact");
    const Effects have = neighbours_.pairs.history.effects, want = laws.effects(false);
    if ((want.plastic != have.plastic) || (want.sliding && !have.sliding) ||
        (want.rolling && !have.rolling) || (want.torsion && !have.torsion) ||
        (want.viscous && !have.viscous))
      throw std::invalid_argument("set_pair_laws: the new laws switch on an effect the scene was "
                                  "built without (its kernels and contact history are chosen at "
                                  "construction)");
    pair_laws_ = laws;
    select_kernels();
    // a contact with local adhesion keeps its own kc; pairs entering the lists take the new laws'
    neighbours_.pairs.history.new_kc = pair_contact().kc;
    update_contact_time();
  }

  /// Local adhesion: the listed pairs whose materials have no law of their own take kc (all
  /// pairs in a scene of one law).
  void System::set_local_adhesion_of_unset_pairs(double kc)
  {
    ContactHistory &h = neighbours_.pairs.history;
    const PairList &pairs = neighbours_.pairs;
    const std::vector<std::uint8_t> &m = particles_.material;
    for (std::size_t c = 0; c < h.kc.size(); ++c)
      if (pair_laws_.materials() == 1 || !pair_laws_.own(m[pairs.i[c]], m[pairs.j[c]]))
        h.kc[c] = kc;
  }

  /// Local adhesion switched on by a restore of a scene of several laws: each listed pair
  /// starts from its own law's kc.
  void System::set_local_adhesion_of_all_pairs()
  {
    ContactHistory &h = neighbours_.pairs.history;
    const PairList &pairs = neighbours_.pairs;
    const std::vector<std::uint8_t> &m = particles_.material;
    for (std::size_t c = 0; c < h.kc.size(); ++c)
      h.kc[c] = pair_laws_.law(m[pairs.i[c]], m[pairs.j[c]]).kc;
  }

  void System::set_pair_adhesion(double kc)
  {
    ContactTable laws = pair_laws_;
    laws.set_unset_adhesion(kc);
    laws.check("particle contact");
    pair_laws_ = laws;
    select_kernels();
    ContactHistory &h = neighbours_.pairs.history;
    h.new_kc = pair_contact().kc;
    set_local_adhesion_of_unset_pairs(kc);
    update_contact_time();
  }

  void System::set_pair_sliding_friction(double mu)
  {
    if (mu > 0 && !neighbours_.pairs.history.effects.sliding)
      throw std::invalid_argument("sliding friction > 0 needs the sliding mode in the scene "
                                  "(a sliding stiffness and friction > 0 in its contact law)");
    ContactTable laws = pair_laws_;
    // with species, the pairs without a sliding spring stay frictionless
    laws.modify_all(
        [mu](ContactParameters &p)
        {
          if (p.sliding.k > 0 || mu == 0)
            p.sliding.mu = mu;
        });
    laws.check("particle contact");
    pair_laws_ = laws;
    select_kernels();
  }

  std::size_t System::heal_pairs(double kc, const std::vector<std::uint8_t> &selected)
  {
    ContactHistory &h = neighbours_.pairs.history;
    if (!h.effects.local_adhesion)
      throw std::invalid_argument("local healing needs a kc per contact: switch on local "
                                  "adhesion in the scene ('Local adhesion = true')");
    if (selected.size() != h.size())
      throw std::invalid_argument("heal_pairs: one flag per listed pair is needed");
    if (!(kc >= 0))
      throw std::invalid_argument("heal_pairs: kc must be >= 0");
    std::size_t changed = 0;
    for (std::size_t c = 0; c < h.size(); ++c)
      if (selected[c])
      {
        h.kc[c] = kc;
        h.broken[c] = 0;
        ++changed;
      }
    update_contact_time();
    return changed;
  }

  /// The time-step check after an adhesion change, on the stiffest adhesion in force.
  void System::update_contact_time()
  {
    double local_kc = 0;
    for (double kc : neighbours_.pairs.history.kc)
      local_kc = std::max(local_kc, kc);
    ContactTable stiffest = pair_laws_;
    stiffest.modify_all([local_kc](ContactParameters &p) { p.kc = std::max(p.kc, local_kc); });
    contact_time_ = shortest_contact_time(particles_, stiffest, walls_);
    dt_warning_ = check_time_step(settings_.time_step, contact_time_);
  }

  void System::set_wall_adhesion(std::size_t w, double kc)
  {
    Wall wall = walls_.at(w);
    wall.contact.kc = kc;
    for (ContactParameters &law : wall.material_contact)
      law.kc = kc;
    for (const ContactParameters &law : wall.laws(pair_laws_.materials()))
      law.check(("wall " + wall.name()).c_str());
    walls_[w] = wall;
    select_kernels();
    update_contact_time();
  }

  void System::evaluate_forces(bool measure)
  {
    compute_forces(0.0, measure);
  }

  void System::compute_forces(double dt, bool measure)
  {
    Particles &P = particles_;
    const std::size_t n = P.size();
    const SimulationSettings &s = settings_;
    const bool gravity = s.gravity.squaredNorm() > 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      P.force[i] = gravity ? Vec3(P.mass[i] * s.gravity) : Vec3::Zero();
      P.torque[i].setZero();
    }
    if (s.background_damping > 0)
      for (std::size_t i = 0; i < n; ++i)
        P.force[i] -= s.background_damping * P.velocity[i];
    if (s.background_spin_damping > 0)
      for (std::size_t i = 0; i < n; ++i)
        P.torque[i] -= s.background_spin_damping * P.radius[i] * P.radius[i] * P.spin[i];

    if (measure)
    {
      tally_.contacts_of = &contacts_of_;
      std::fill(contacts_of_.begin(), contacts_of_.end(), 0);
      tally_.reset();
    }
    const KernelLaws laws{pair_kernel_laws_.data(), pair_laws_.materials(), avx2_kernels_,
                          pair_lanes_};
    (measure ? pair_kernel_measure_
             : pair_kernel_)(laws, neighbours_.pairs, P, cell_, dt, tally_, broken_,
                             settings_.threads > 1 ? &pair_threads_ : nullptr);
    for (std::size_t w = 0; w < walls_.size(); ++w)
      (measure ? wall_kernels_measure_
               : wall_kernels_)[w](KernelLaws{wall_kernel_laws_[w].data(), 1, avx2_kernels_},
                                   neighbours_.walls[w], walls_[w], P, dt, tally_, broken_);
  }

  void System::step(bool measure)
  {
    Particles &P = particles_;
    const std::size_t n = P.size();
    const double dt = settings_.time_step, half = 0.5 * dt;
    // a stress-controlled cell reads the stress of every step
    measure =
        measure || settings_.track_energy || (periodic_ && cell_.control.any_stress_control());
    if (periodic_) // the stress only matters to (and is only measured for) a servo
      cell_.update_velocity_gradient(cell_.control.any_stress_control() ? stress() : Mat3::Zero(),
                                     dt, mean_radius_, pair_laws_.stiffest_normal(),
                                     contact_time_.tc);

    // a periodic cell moves the particles with its deformation
    const double max_speed_sq = kick_and_drift(P, half, dt, !periodic_, avx2_kernels_);
    const Mat3 moment_before = tally_.moment;
    if (periodic_)
      deform_cell(dt);
    else
      move_walls(walls_, box_, time_, dt, mean_radius_, contact_time_.tc);

    const double moved =
        periodic_ ? neighbours_.max_displacement(P, cell_) : neighbours_.max_displacement(P);
    if (!std::isfinite(moved) || std::sqrt(max_speed_sq) * dt > 0.05 * min_radius_)
      check_divergence(moved);
    if (periodic_
            ? neighbours_.rebuild_due(moved, 0, neighbours_.max_cell_stretch(cell_, max_radius_))
            : neighbours_.rebuild_due(moved, neighbours_.max_wall_displacement(walls_)))
      build_lists();

    std::vector<double> &wall_force_before = wall_force_before_;
    wall_force_before.resize(walls_.size());
    for (std::size_t w = 0; w < walls_.size(); ++w)
      wall_force_before[w] = walls_[w].normal_force;
    compute_forces(dt, measure);
    kick(P, half, avx2_kernels_);

    if (settings_.track_energy)
    {
      // Powers at the mid-step velocities (what the step's forces saw).
      ledger_.add_contacts(tally_);
      for (std::size_t w = 0; w < walls_.size(); ++w)
        ledger_.wall_work += 0.5 * (wall_force_before[w] + walls_[w].normal_force) *
                             walls_[w].side * walls_[w].velocity * dt;
      // The cell's boundary work, V sigma : L dt with compression positive (contact stress;
      // the fluctuation velocities' kinetic stress does no boundary work).
      if (periodic_)
        ledger_.wall_work -= 0.5 * (moment_before + tally_.moment).cwiseProduct(cell_.L).sum() * dt;
      for (std::size_t i = 0; i < n; ++i)
      {
        const Vec3 v_mid = P.velocity[i] - half * P.inv_mass[i] * P.force[i];
        const Vec3 w_mid = P.spin[i] - half * P.inv_inertia[i] * P.torque[i];
        ledger_.gravity_work += P.mass[i] * settings_.gravity.dot(v_mid) * dt;
        ledger_.background +=
            (settings_.background_damping * v_mid.squaredNorm() +
             settings_.background_spin_damping * P.radius[i] * P.radius[i] * w_mid.squaredNorm()) *
            dt;
      }
    }
    time_ += dt;
    ++step_;
    if (good_state_interval_ > 0 && step_ % good_state_interval_ == 0)
      last_good_ = state();
  }

  /// The cell deforms by F = I + L dt over the step and carries the particles with it:
  /// x <- F x + dt v, v being the fluctuation velocity.
  void System::deform_cell(double dt)
  {
    Particles &P = particles_;
    const Mat3 F = Mat3::Identity() + dt * cell_.L;
    cell_.H = F * cell_.H;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      const Vec3 carried = F.lazyProduct(P.position[i]); // (not in place: lazy products alias)
      P.position[i] = carried + dt * P.velocity[i];
    }
  }

  void System::check_divergence(double moved)
  {
    const Particles &P = particles_;
    std::size_t worst = 0;
    double worst_speed = -1;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      const double s = P.velocity[i].norm() + P.spin[i].norm() * P.radius[i];
      if (!std::isfinite(s) || !P.position[i].allFinite())
      {
        worst = i;
        worst_speed = s;
        break;
      }
      if (s > worst_speed)
      {
        worst = i;
        worst_speed = s;
      }
    }
    if (std::isfinite(moved) && worst_speed * settings_.time_step <= 0.05 * P.min_radius())
      return;
    std::ostringstream s;
    s << "the simulation diverged at step " << step_ + 1 << " (t = " << time_ << " s): particle "
      << worst << " has speed " << P.velocity[worst].norm() << " m/s and spin "
      << P.spin[worst].norm() << " rad/s (position " << P.position[worst].transpose() << ")";
    if (good_state_interval_ == 0)
    {
      s << ". Usual causes: a time step too large for the stiffest contact (tc = "
        << contact_time_.tc << " s) or a deformation faster than the particles can follow";
      throw SimulationDiverged(s.str()); // the owner restores its own last good state
    }
    // Its deepest listed contact points at the cause.
    double deepest = 0;
    std::uint32_t partner = 0;
    const PairList &pairs = neighbours_.pairs;
    for (std::size_t c = 0; c < pairs.size(); ++c)
      if (pairs.i[c] == worst || pairs.j[c] == worst)
      {
        const std::uint32_t o = pairs.i[c] == worst ? pairs.j[c] : pairs.i[c];
        Vec3 shift = Vec3::Zero();
        if (!pairs.image.empty())
          shift = (pairs.i[c] == worst ? 1.0 : -1.0) * cell_.shift(pairs.image[c]);
        const double delta =
            P.radius[worst] + P.radius[o] -
            (last_good_.particles.position[worst] - last_good_.particles.position[o] + shift)
                .norm();
        if (delta > deepest)
        {
          deepest = delta;
          partner = o;
        }
      }
    if (deepest > 0)
      s << "; its deepest contact in the last good state was with particle " << partner
        << " (overlap " << deepest / P.radius[worst] << " radii)";
    s << ". The state was reset to step " << last_good_.step
      << ". Usual causes: a time step too large for the stiffest contact (tc = " << contact_time_.tc
      << " s), initial overlaps, or walls driven faster than the particles can follow";
    restore(last_good_);
    throw SimulationDiverged(s.str());
  }

  void System::set_good_state_interval(std::uint64_t steps)
  {
    good_state_interval_ = steps;
    if (steps == 0)
      last_good_ = SystemState();
  }

  SystemState System::state() const
  {
    SystemState s;
    s.particles = particles_;
    for (const Wall &w : walls_)
    {
      s.wall_position.push_back(w.position);
      s.wall_start_position.push_back(w.start_position);
      s.wall_start_time.push_back(w.start_time);
      s.wall_velocity.push_back(w.velocity);
      s.wall_normal_force.push_back(w.normal_force);
    }
    s.periodic = periodic_;
    s.cell = cell_.H;
    s.velocity_gradient = cell_.L;
    s.contact_moment = tally_.moment;
    s.neighbours = neighbours_;
    s.ledger = ledger_;
    s.time = time_;
    s.step = step_;
    s.broken_contacts = broken_;
    s.protocol_stage = protocol_stage_;
    return s;
  }

  void System::restore(const SystemState &saved, bool adapt_effects)
  {
    if (saved.periodic != periodic_)
      throw std::invalid_argument(std::string("the saved state is of a ") +
                                  (saved.periodic ? "periodic" : "walled") +
                                  " scene, this scene is " + (periodic_ ? "periodic" : "walled"));
    if (saved.particles.size() != particles_.size() || saved.wall_position.size() != walls_.size())
      throw std::invalid_argument("the saved state has " + std::to_string(saved.particles.size()) +
                                  " particles and " + std::to_string(saved.wall_position.size()) +
                                  " walls, the scene " + std::to_string(particles_.size()) +
                                  " and " + std::to_string(walls_.size()));
    NeighbourList lists = saved.neighbours;
    const bool local_added = !lists.pairs.history.effects.local_adhesion &&
                             neighbours_.pairs.history.effects.local_adhesion;
    // This scene's effects decide the history entries; a state made with other ones is only
    // accepted when asked to adapt (and plasticity cannot be added).
    bool same = true;
    auto take_effects = [&](ContactHistory &h, const ContactHistory &own)
    {
      if (std::isnan(h.new_kc)) // a file that did not record it (format 1): the scene's
        h.new_kc = own.new_kc;
      if (adapt_effects && !h.same_entries(own.effects))
        h.adapt_to(own.effects);
      same = same && h.same_entries(own.effects);
      h.effects = own.effects;
    };
    take_effects(lists.pairs.history, neighbours_.pairs.history);
    for (std::size_t w = 0; w < walls_.size(); ++w)
      take_effects(lists.walls[w].history, neighbours_.walls[w].history);
    if (!same)
      throw std::invalid_argument(
          "the saved state was made with other contact effects (plasticity or friction modes) "
          "than the scene; continue it with the scene that made it");

    particles_ = saved.particles;
    cache_radius_data();
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
      walls_[w].position = saved.wall_position[w];
      walls_[w].start_position = saved.wall_start_position[w];
      walls_[w].start_time = saved.wall_start_time[w];
      walls_[w].velocity = saved.wall_velocity[w];
      walls_[w].normal_force = saved.wall_normal_force[w];
    }
    if (periodic_)
    {
      cell_.H = saved.cell;
      cell_.L = saved.velocity_gradient;
    }
    neighbours_ = std::move(lists);
    update_new_pair_kc(); // the scene's, not recorded in state files
    if (local_added && adapt_effects && !pair_laws_.uniform())
      set_local_adhesion_of_all_pairs(); // adapt_to gave all the scene's new_kc
    pair_threads_.lists_current = false;
    // The skin is this scene's setting (a speed knob: results do not depend on it).
    if (neighbours_.skin() != settings_.skin)
    {
      neighbours_.set_skin(settings_.skin);
      build_lists();
    }
    ledger_ = saved.ledger;
    time_ = saved.time;
    step_ = saved.step;
    broken_ = saved.broken_contacts;
    protocol_stage_ = saved.protocol_stage;
    contacts_of_.assign(particles_.size(), 0);
    tally_.reset();
    tally_.moment = saved.contact_moment;
    // a divergence falls back to this state, not to one from before the restore
    if (good_state_interval_ > 0)
      last_good_ = state();
  }
} // namespace fe2dem::dem
