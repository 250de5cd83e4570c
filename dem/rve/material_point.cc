#include "material_point.h"

#include "../io/atomic_write.h"
#include "../io/hdf5_file.h"
#include "../io/state_file.h"
#include "../observables.h"
#include "contact_stiffness.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fe2dem::dem::rve
{
  namespace
  {
    /// Voigt order (11, 22, 33, 23, 13, 12) as index pairs.
    constexpr int kVoigt[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};

    /// C_IJ from C_ijkl, averaged over the minor symmetries (a symmetric strain only sees the
    /// kl-symmetric part; the stress returned is the ij-symmetric part).
    Matrix6 voigt(const Tensor4 &C)
    {
      Matrix6 v;
      for (int I = 0; I < 6; ++I)
        for (int J = 0; J < 6; ++J)
        {
          const int i = kVoigt[I][0], j = kVoigt[I][1], k = kVoigt[J][0], l = kVoigt[J][1];
          v(I, J) = 0.25 * (C(3 * i + j, 3 * k + l) + C(3 * j + i, 3 * k + l) +
                            C(3 * i + j, 3 * l + k) + C(3 * j + i, 3 * l + k));
        }
      return v;
    }

    System make_system(const RveScene &scene, const SystemState &state)
    {
      if (!state.periodic)
        throw std::invalid_argument("a material point needs a periodic sample (the state is of a "
                                    "walled scene)");
      PeriodicCell cell;
      cell.H = state.cell;
      System system(state.particles, cell, scene.pair_contact, scene.settings);
      system.set_good_state_interval(0); // the point keeps its committed state: one copy less
      system.restore(state);
      return system;
    }

    /// The system's state with a measured force evaluation, leaving the system untouched (a
    /// re-evaluation may move history entries by an ulp, and restore() must stay bit-exact).
    Observables observe_copy(const System &system)
    {
      System copy = system;
      copy.evaluate_forces(true);
      return observe(copy);
    }

    const char *const kFormat = "fe2dem RVE material point";
    constexpr double kVersion = 1;

    /// Every scalar of the scene, named, for the file (doubles are stored exactly).
    template <class Scene, class Visit>
    void visit_scene(Scene &scene, Visit &&visit)
    {
      auto &c = scene.pair_contact;
      visit("k1", c.k1);
      visit("k2_max", c.k2_max);
      visit("kc", c.kc);
      visit("phi_f", c.phi_f);
      visit("gamma", c.gamma);
      for (auto [name, m] :
           {std::pair{"sliding", &c.sliding}, {"rolling", &c.rolling}, {"torsion", &c.torsion}})
      {
        visit(std::string(name) + "_k", m->k);
        visit(std::string(name) + "_gamma", m->gamma);
        visit(std::string(name) + "_mu", m->mu);
      }
      auto &s = scene.settings;
      visit("time_step", s.time_step);
      visit("gravity_x", s.gravity[0]);
      visit("gravity_y", s.gravity[1]);
      visit("gravity_z", s.gravity[2]);
      visit("background_damping", s.background_damping);
      visit("background_spin_damping", s.background_spin_damping);
      visit("skin", s.skin);
    }
  } // namespace

  Vector6 to_voigt(const Mat3 &t, bool engineering)
  {
    Vector6 v;
    for (int I = 0; I < 6; ++I)
    {
      const int i = kVoigt[I][0], j = kVoigt[I][1];
      v[I] = 0.5 * (t(i, j) + t(j, i)) * (engineering && i != j ? 2.0 : 1.0);
    }
    return v;
  }

  Mat3 from_voigt(const Vector6 &v, bool engineering)
  {
    Mat3 t;
    for (int I = 0; I < 6; ++I)
    {
      const int i = kVoigt[I][0], j = kVoigt[I][1];
      t(i, j) = t(j, i) = v[I] * (engineering && i != j ? 0.5 : 1.0);
    }
    return t;
  }

  LoadSettings LoadSettings::uniaxial_stress(int axis, double lateral, std::uint64_t steps,
                                             std::uint64_t relax_steps)
  {
    LoadSettings l;
    l.steps = steps;
    l.relax_steps = relax_steps;
    l.stress_controlled.setConstant(true);
    l.stress_controlled(axis, axis) = false;
    for (int d = 0; d < 3; ++d)
      if (d != axis)
        l.target_stress(d, d) = lateral;
    return l;
  }

  std::vector<std::string> InternalVariables::names()
  {
    return {"coordination",  "solid_fraction",    "contacts", "broken_fraction",
            "stored_energy", "dissipated_energy", "damage",   "kc"};
  }

  std::vector<double> InternalVariables::values() const
  {
    return {coordination,  solid_fraction,    contacts, broken_fraction,
            stored_energy, dissipated_energy, damage,   kc};
  }

  MaterialPoint::MaterialPoint(const RveScene &scene, const SystemState &prepared)
      : scene_(scene)
      , system_(make_system(scene, prepared))
      , committed_(prepared)
      , committed_kc_(scene.pair_contact.kc)
  {
    const Observables o = observe_copy(system_);
    reference_.cell = prepared.cell;
    reference_.contacts = double(o.contacts);
    reference_.broken_contacts = double(prepared.broken_contacts);
    reference_.stiffness = voigt(contact_network_stiffness(system_)).trace();
    if (scene.settings.track_energy)
    {
      // the ledger counts from the prepared sample on
      System measured = system_;
      measured.evaluate_forces(true);
      start_energy_tracking(measured, committed_.ledger);
      system_.restore(committed_);
    }
  }

  MaterialPoint::MaterialPoint(const RveScene &scene, const SystemState &committed,
                               double committed_kc, const Reference &reference)
      : scene_(scene)
      , system_(make_system(scene, committed))
      , committed_(committed)
      , committed_kc_(committed_kc)
      , reference_(reference)
  {
    system_.set_pair_adhesion(committed_kc);
  }

  Mat3 MaterialPoint::apply(const Mat3 &dG, const LoadSettings &s)
  {
    system_.restore(committed_);
    const double dt = system_.settings().time_step;
    std::uint64_t steps = s.steps;
    if (s.strain_rate > 0)
      steps = std::max<std::uint64_t>(
          s.min_steps, std::uint64_t(std::ceil(dG.cwiseAbs().maxCoeff() / (s.strain_rate * dt))));
    if (steps == 0 || !dG.allFinite())
      throw std::invalid_argument("material point: an increment needs a finite displacement "
                                  "gradient and at least one step");
    CellControl control;
    control.stress_controlled = s.stress_controlled;
    control.target_stress = -s.target_stress; // the engine counts compression positive
    control.check();
    // H(t) = H_c + (t/T) dG H_c: dH/dt = dG H_c / T = L H, so L = (dG H_c / T) H^-1 each step,
    // which makes the explicit update H += dt L H exactly linear in time.
    const Mat3 cell_rate = dG * committed_.cell / (double(steps) * dt);
    const std::uint64_t total = steps + s.relax_steps;
    try
    {
      for (std::uint64_t k = 0; k < total; ++k)
      {
        control.velocity_gradient =
            k < steps ? Mat3(cell_rate * system_.cell().H.inverse()) : Mat3::Zero();
        system_.cell().control = control;
        system_.step(k + 1 == total);
      }
    }
    catch (const SimulationDiverged &)
    {
      system_.restore(committed_);
      throw;
    }
    return stress();
  }

  Mat3 MaterialPoint::stress() const
  {
    const Mat3 s = system_.stress();
    return -0.5 * (s + s.transpose());
  }

  Matrix6 MaterialPoint::tangent(TangentMethod method, const TangentSettings &settings)
  {
    const SystemState trial = system_.state();
    Matrix6 C;
    if (method == TangentMethod::contact_network)
    {
      system_.restore(committed_);
      C = voigt(contact_network_stiffness(system_));
    }
    else
    {
      if (!(settings.strain > 0) || settings.steps == 0)
        throw std::invalid_argument("perturbation tangent: the strain and the steps must be > 0");
      LoadSettings load;
      load.steps = settings.steps;
      // Forward differences against a run without strain over the same steps, so that what the
      // committed state does by itself (residual motion) cancels.
      const Mat3 base = settings.central ? Mat3::Zero() : apply(Mat3::Zero(), load);
      C.setZero();
      for (int J = 0; J < 6; ++J)
      {
        if (!settings.columns[J])
          continue;
        Vector6 e = Vector6::Zero();
        e[J] = settings.strain;
        const Mat3 dG = from_voigt(e, true);
        const Mat3 plus = apply(dG, load);
        const Mat3 minus = settings.central ? apply(-dG, load) : base;
        C.col(J) = to_voigt(plus - minus, false) / (settings.central ? 2 : 1) / settings.strain;
      }
    }
    system_.restore(trial);
    return C;
  }

  void MaterialPoint::commit()
  {
    committed_ = system_.state();
    committed_kc_ = system_.pair_contact().kc;
  }

  void MaterialPoint::rollback()
  {
    system_.restore(committed_);
    system_.set_pair_adhesion(committed_kc_);
  }

  void MaterialPoint::set_adhesion(double kc)
  {
    system_.set_pair_adhesion(kc);
  }

  InternalVariables MaterialPoint::internal_variables() const
  {
    const Observables o = observe_copy(system_);
    const double V = o.volume;
    InternalVariables v;
    v.coordination = o.coordination;
    v.solid_fraction = o.solid_fraction;
    v.contacts = double(o.contacts);
    v.broken_fraction =
        reference_.contacts > 0
            ? (double(system_.broken_contacts()) - reference_.broken_contacts) / reference_.contacts
            : 0.0;
    v.stored_energy = (o.stored_normal + o.stored_springs) / V;
    v.dissipated_energy = (o.plastic + o.friction + o.viscous + o.background) / V;
    v.damage = reference_.stiffness > 0
                   ? 1 - voigt(contact_network_stiffness(system_)).trace() / reference_.stiffness
                   : 0.0;
    v.kc = system_.pair_contact().kc;
    return v;
  }

  Mat3 MaterialPoint::strain_from_start() const
  {
    return system_.cell().H * reference_.cell.inverse() - Mat3::Identity();
  }

  void MaterialPoint::write(io::Hdf5File &f) const
  {
    io::write_state(f, committed_);
    f.write_attribute("rve_format", kFormat);
    f.write_attribute("rve_version", kVersion);
    visit_scene(scene_, [&](const std::string &name, double value)
                { f.write_attribute("rve_" + name, value); });
    f.write_attribute("rve_track_energy", scene_.settings.track_energy ? 1.0 : 0.0);
    f.write_attribute("rve_committed_kc", committed_kc_);
    std::vector<double> cell(reference_.cell.data(), reference_.cell.data() + 9);
    f.write("rve_reference_cell", cell);
    f.write_attribute("rve_reference_contacts", reference_.contacts);
    f.write_attribute("rve_reference_broken_contacts", reference_.broken_contacts);
    f.write_attribute("rve_reference_stiffness", reference_.stiffness);
  }

  MaterialPoint MaterialPoint::read(const io::Hdf5File &f)
  {
    std::string format;
    try
    {
      format = f.read_string_attribute("rve_format");
    }
    catch (const std::runtime_error &)
    {
    }
    if (format != kFormat)
      throw std::runtime_error("'" + f.path() + "' is not a fe2dem RVE material point");
    if (f.read_attribute("rve_version") != kVersion)
      throw std::runtime_error("material point '" + f.path() +
                               "' has an unsupported format version");
    RveScene scene;
    visit_scene(scene, [&](const std::string &name, double &value)
                { value = f.read_finite_attribute("rve_" + name); });
    scene.settings.track_energy = f.read_attribute("rve_track_energy") != 0;
    Reference r;
    const std::vector<double> cell = f.read_finite_doubles("rve_reference_cell");
    if (cell.size() != 9)
      throw std::runtime_error("material point '" + f.path() +
                               "': bad 'rve_reference_cell' (corrupt file?)");
    std::copy(cell.begin(), cell.end(), r.cell.data());
    r.contacts = f.read_finite_attribute("rve_reference_contacts");
    r.broken_contacts = f.read_finite_attribute("rve_reference_broken_contacts");
    r.stiffness = f.read_finite_attribute("rve_reference_stiffness");
    return MaterialPoint(scene, io::read_state(f), f.read_finite_attribute("rve_committed_kc"), r);
  }

  void MaterialPoint::save(const std::string &path) const
  {
    io::write_atomically(path,
                         [&](const std::string &tmp)
                         {
                           io::Hdf5File f(tmp, io::Hdf5File::Mode::create);
                           write(f);
                         });
  }

  MaterialPoint MaterialPoint::load(const std::string &path)
  {
    return read(io::Hdf5File(path, io::Hdf5File::Mode::read));
  }

  std::vector<char> MaterialPoint::to_bytes() const
  {
    io::Hdf5File f = io::Hdf5File::in_memory();
    write(f);
    return f.image();
  }

  MaterialPoint MaterialPoint::from_bytes(const std::vector<char> &bytes)
  {
    return read(io::Hdf5File(bytes));
  }
} // namespace fe2dem::dem::rve
