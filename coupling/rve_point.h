#pragma once
// One quadrature point of the FE^2 material: its own periodic DEM sample, the committed record
// that output, healing and checkpoints read, and the adaptive modes' state (a frozen point's
// elastic range; a shared point's cluster, coupling/shared_points.h). Used by rve_material.cc
// and shared_points.cc only.
#include "rve_material.h"
#include "shared_points.h"

#include "dem/io/vtu_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <istream>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fe2dem::coupling::detail
{
  using dem::Mat3;

  inline std::string where(const dealii::Point<3> &x, int dim)
  {
    std::ostringstream s;
    s.precision(6);
    s << "the RVE at (";
    for (int d = 0; d < dim; ++d)
      s << (d ? ", " : "") << x[d];
    s << ")";
    return s.str();
  }

  template <int dim>
  dealii::Point<3> to_3d(const dealii::Point<dim> &p)
  {
    dealii::Point<3> q;
    for (unsigned int d = 0; d < dim; ++d)
      q[d] = p[d];
    return q;
  }

  /// The committed state's values beyond the trial response, kept so that output and healing
  /// need no re-measurement and a checkpoint restores them exactly.
  struct CommittedRecord
  {
    dem::rve::InternalVariables variables;
    double stress_zz = 0;
    double healed = 0;          // 0 or 1
    std::uint64_t commits = 0;  // converged steps seen (the initial state is the first)
    std::uint64_t dem_step = 0; // the engine's step counter of the committed state
  };

  template <int dim>
  class RvePoint : public fem::MaterialPoint<dim>
  {
  public:
    RvePoint(const RveMaterial<dim> &material, std::size_t sample,
             const dealii::Point<dim> &location)
        : material(material)
        , rve(material.samples()[sample])
        , sample(sample)
        , location(location)
    {
      record.variables = material.sample_variables(sample);
      record.dem_step = rve.system().step_count();
      committed_stress = last_stress = in_plane(rve.stress());
    }

    bool evaluate(const fem::EvaluationContext &context,
                  const dealii::SymmetricTensor<2, dim> &strain_increment,
                  fem::MaterialResponse<dim> &response, std::string &reason) override
    {
      const RveMaterialParameters &p = material.get_parameters();
      trial_strain = strain + strain_increment;
      frozen_trial = may_freeze(context);
      if (frozen_trial)
      {
        response.stress = range.predict(trial_strain);
        response.tangent = range.model_stiffness();
        return true;
      }
      // the strain of the frozen steps (or a departed shared point's difference from its
      // cluster's) is converged history: the RVE runs it first, once
      if (behind_increments > 0 && !catch_up(reason))
        return false;
      const dealii::SymmetricTensor<2, dim> &increment = strain_increment;
      const Mat3 dG = to_cell(increment);
      if (!dG.allFinite())
        return refuse(reason, "the strain increment is not finite");
      const double largest = dG.cwiseAbs().maxCoeff();
      if (p.max_strain_increment > 0 && largest > p.max_strain_increment)
        return refuse(reason, "strain increment " + std::to_string(largest) +
                                  " above Material/RVE/Maximum strain increment (" +
                                  std::to_string(p.max_strain_increment) + ")");
      try
      {
        const bool consistent = p.tangent == RveTangent::consistent || is_replica ||
                                (p.consistent_after > 0 && context.iteration > p.consistent_after);
        Perturbed perturbed;
        if (consistent)
          perturbed = differentiate(increment); // first: the trial state is the last run's
        else if (!tangent_valid)
          update_tangent(); // of the committed state, before apply() leaves it
        const Mat3 sigma = rve.apply(dG, p.load);
        if (!sigma.allFinite())
        {
          rve.rollback();
          return refuse(reason, "the stress is not finite");
        }
        const std::uint64_t steps = rve.system().step_count() - record.dem_step;
        material.count(steps, rve.system().particles().size());
        response.stress = trial_stress = in_plane(sigma);
        rve_trial = true;
        if (consistent)
          finish_differences(perturbed, response.stress);
        else if (p.secant_update)
          update_secant(increment, response.stress);
        response.tangent = tangent;
        trial_stress_zz = sigma(2, 2);
        return true;
      }
      catch (const std::exception &e) // SimulationDiverged: the RVE is back at its committed state
      {
        return refuse(reason, e.what());
      }
    }

    bool commit(const fem::EvaluationContext &context) override
    {
      ++record.commits;
      strain = trial_strain;
      if (cluster >= 0) // answered from the cluster's replica, whose committed state becomes
      {                 // ours in SharedPoints::finish_commit
        const bool healed = material.shared_points().commit(std::size_t(cluster), context);
        answered_stress = trial_stress;
        material.count_shared_commit();
        return healed;
      }
      if (frozen_trial)
      {
        if (rve_trial) // a DEM iterate earlier in this step
          rollback_rve();
        ++frozen_steps;
        ++behind_increments;
        material.count_commit(true, -1);
        write_snapshot(context.time);
        return false;
      }
      rve.commit();
      committed_stress = last_stress;
      last_increment = 0;
      record.stress_zz = trial_stress_zz;
      record.dem_step = rve.system().step_count();
      record.variables = rve.internal_variables();
      tangent_valid = false;
      if (material.get_parameters().tangent == RveTangent::consistent || is_replica)
        committed_tangent = tangent; // the converged iterate's (update_tangent computes none)
      const AdaptivitySettings &adaptivity = material.get_parameters().adaptivity;
      if (adaptivity.enabled)
      {
        range.observe(strain, trial_stress, tangent, adaptivity.tolerance);
        if (!is_replica)
          material.count_commit(false, catch_up_error);
        catch_up_error = -1;
      }
      rve_strain = strain;
      frozen_steps = behind_increments = 0;
      rve_trial = false;
      const RveHealing &h = material.get_parameters().healing;
      bool healed_now = false;
      if (record.healed == 0 && material.healing_region().contains(location) &&
          healing_fires(h, context.time, record.variables))
      {
        rve.set_adhesion(h.adhesion);
        rve.commit();
        record.healed = 1;
        record.variables = rve.internal_variables();
        range.close(); // the healed sample answers differently
        healed_now = true;
      }
      write_snapshot(context.time);
      return healed_now;
    }

    void rollback() override
    {
      if (cluster >= 0) // (the replica rolls back once, whichever member asks first)
        material.shared_points().rollback(std::size_t(cluster));
      rollback_rve();
    }

    std::vector<double> internal_variables() const override
    {
      std::vector<double> v = record.variables.values();
      if (dim == 2)
        v.push_back(record.stress_zz);
      v.push_back(record.healed);
      v.push_back(double(sample));
      if (material.get_parameters().adaptivity.enabled)
      {
        v.push_back(cluster >= 0 ? 2.0 : frozen_steps == 0 ? 1.0 : 0.0);
        v.push_back(double(frozen_steps));
      }
      return v;
    }

    void save(std::ostream &out) const override
    {
      const std::vector<char> bytes = rve.to_bytes();
      const std::uint64_t n = bytes.size(), s = sample;
      out.write(reinterpret_cast<const char *>(&n), sizeof n);
      out.write(bytes.data(), std::streamsize(n));
      out.write(reinterpret_cast<const char *>(&s), sizeof s);
      out.write(reinterpret_cast<const char *>(&record), sizeof record);
      out.write(reinterpret_cast<const char *>(&strain), sizeof strain);
      out.write(reinterpret_cast<const char *>(&rve_strain), sizeof rve_strain);
      out.write(reinterpret_cast<const char *>(&frozen_steps), sizeof frozen_steps);
      range.save(out);
      if (cluster >= 0) // a tagged block, so that the records of other points stay as they were
      {
        out.write(kSharedTag, sizeof kSharedTag);
        out.write(reinterpret_cast<const char *>(&cluster), sizeof cluster);
        out.write(reinterpret_cast<const char *>(&answered_stress), sizeof answered_stress);
        out.write(reinterpret_cast<const char *>(&shared), sizeof shared);
        out.write(reinterpret_cast<const char *>(&committed_tangent), sizeof committed_tangent);
      }
    }

    void load(std::istream &in) override
    {
      std::uint64_t n = 0, s = 0;
      in.read(reinterpret_cast<char *>(&n), sizeof n);
      if (!in || n > (std::uint64_t(1) << 40))
        throw std::runtime_error("checkpoint: a damaged RVE record");
      std::vector<char> bytes(n);
      in.read(bytes.data(), std::streamsize(n));
      in.read(reinterpret_cast<char *>(&s), sizeof s);
      in.read(reinterpret_cast<char *>(&record), sizeof record);
      in.read(reinterpret_cast<char *>(&strain), sizeof strain);
      in.read(reinterpret_cast<char *>(&rve_strain), sizeof rve_strain);
      in.read(reinterpret_cast<char *>(&frozen_steps), sizeof frozen_steps);
      if (!in || s >= material.samples().size())
        throw std::runtime_error("checkpoint: a damaged RVE record");
      range.load(in);
      const auto at = in.tellg();
      char tag[sizeof kSharedTag] = {};
      if (in.read(tag, sizeof tag) && std::memcmp(tag, kSharedTag, sizeof tag) == 0)
      {
        in.read(reinterpret_cast<char *>(&cluster), sizeof cluster);
        in.read(reinterpret_cast<char *>(&answered_stress), sizeof answered_stress);
        in.read(reinterpret_cast<char *>(&shared), sizeof shared);
        in.read(reinterpret_cast<char *>(&committed_tangent), sizeof committed_tangent);
        if (!in || cluster < 0 || !material.get_parameters().adaptivity.sharing)
          throw std::runtime_error(
              "checkpoint: a shared point's record" +
              std::string(material.get_parameters().adaptivity.sharing
                              ? " is damaged"
                              : " (the run had Material/RVE/Adaptivity/Sharing = true: restart "
                                "it so)"));
      }
      else
      {
        in.clear();
        in.seekg(at);
        cluster = -1;
      }
      behind_increments = frozen_steps;
      rve = dem::rve::MaterialPoint::from_bytes(bytes);
      sample = s;
      tangent_valid = false;
      committed_stress = last_stress = in_plane(rve.stress());
      last_increment = 0;
    }

    const dealii::Point<dim> &position() const { return location; }
    void show_as_snapshot(unsigned int index) { snapshot = int(index); }

    // --- shared points (shared_points.h) ---
    int member_of() const { return cluster; }
    const ClusterRecord &cluster_record() const { return shared; }
    void join(std::size_t c) { cluster = int(c); }
    const dealii::SymmetricTensor<2, dim> &committed_strain() const { return strain; }
    /// A member's strain less its cluster's (whose committed state its RVE holds).
    dealii::SymmetricTensor<2, dim> gap() const { return strain - rve_strain; }

    /// This iterate's answer: the replica's response at the cluster's centre, corrected to
    /// first order to this point's trial strain.
    void follow(const fem::MaterialResponse<dim> &replica,
                const dealii::SymmetricTensor<2, dim> &centre,
                const dealii::SymmetricTensor<2, dim> &strain_increment,
                fem::MaterialResponse<dim> &response)
    {
      frozen_trial = false;
      trial_strain = strain + strain_increment;
      response.stress = trial_stress = replica.stress + replica.tangent * (trial_strain - centre);
      response.tangent = replica.tangent;
    }

    /// Leaves its cluster for good; its next evaluate first runs its gap on its RVE (the
    /// cluster's committed state), at the loading rate of increments of @p step (the cluster's
    /// last strain step, largest component).
    void leave_cluster(double step)
    {
      cluster = -1;
      behind_increments = increments_for(gap(), step);
    }

    /// The a-posteriori check of a member: two copies of its RVE (the cluster's committed
    /// state) run, for the same DEM steps, its gap and no strain at all (as leave_cluster's
    /// catch-up would: at the loading rate); the difference of their stresses is what the gap
    /// does, and its departure from the first-order correction (the replica's tangent times the
    /// gap) relative to the member's answer is the returned error. Beyond @p tolerance the
    /// member leaves the cluster with the state that ran its gap. < 0: a run failed (it stays).
    double check(double tolerance, double step)
    {
      const RveMaterialParameters &p = material.get_parameters();
      dem::rve::LoadSettings load = p.load;
      if (!(load.strain_rate > 0))
        load.steps *= increments_for(gap(), step);
      dem::rve::MaterialPoint probe = rve, still = rve;
      Mat3 sigma, sigma_still;
      try
      {
        sigma = probe.apply(to_cell(gap()), load);
        sigma_still = still.apply(Mat3::Zero(), load);
      }
      catch (const std::exception &) // diverged
      {
        return -1;
      }
      for (const dem::rve::MaterialPoint *run : {&probe, &still})
        material.count(run->system().step_count() - record.dem_step,
                       run->system().particles().size());
      if (!sigma.allFinite() || !sigma_still.allFinite())
        return -1;
      const dealii::SymmetricTensor<2, dim> exact = in_plane(sigma);
      const dealii::SymmetricTensor<2, dim> miss =
          exact - in_plane(sigma_still) - committed_tangent * gap();
      const double scale = std::max(exact.norm(), answered_stress.norm());
      const double error = scale > 0 ? miss.norm() / scale : 0;
      if (error > tolerance)
      {
        probe.commit();
        rve = std::move(probe);
        cluster = -1;
        rve_strain = strain;
        record.dem_step = rve.system().step_count();
        record.variables = rve.internal_variables();
        record.stress_zz = sigma(2, 2);
        committed_stress = last_stress = exact;
        range.observe(strain, exact, tangent, p.adaptivity.tolerance);
      }
      return error;
    }

    /// Becomes the replica of the cluster whose member @p member is (every member's RVE holds
    /// the cluster's committed state).
    void become_replica_of(const RvePoint &member)
    {
      adopt(member);
      record.commits = member.record.commits; // (bounds a catch-up's rate: increments_for)
      strain = rve_strain;
      is_replica = true;
    }
    /// ... of a cluster formed this step by members that left one cluster: it first runs, at
    /// the loading rate, from their shared state to @p committed (their committed strains'
    /// centre), as a member that leaves runs its gap.
    void start_behind(const dealii::SymmetricTensor<2, dim> &committed, double step)
    {
      strain = committed;
      behind_increments = strain == rve_strain ? 0 : increments_for(gap(), step);
    }
    /// A member's commit, finished: its cluster's replica's committed state becomes its RVE.
    void take_cluster_state(const RvePoint &replica, const ClusterRecord &record, double time)
    {
      adopt(replica);
      shared = record;
      write_snapshot(time);
    }
    /// A replica's committed state, for the ranks that do not run it (take_cluster_state).
    void save_replica(std::ostream &out) const
    {
      save(out);
      out.write(reinterpret_cast<const char *>(&committed_tangent), sizeof committed_tangent);
    }
    void load_replica(std::istream &in)
    {
      load(in);
      in.read(reinterpret_cast<char *>(&committed_tangent), sizeof committed_tangent);
      if (!in)
        throw std::runtime_error("a cluster's state arrived incomplete");
    }
    /// Moves to the cluster @p c (formed this step by members that left the same one).
    void move_to(std::size_t c) { cluster = int(c); }
    std::size_t sample_index() const { return sample; }

  private:
    /// The committed state of @p other (a cluster's replica, or a member of it) as this point's
    /// RVE; the point's own macro strain stays (its RVE is behind it by the gap).
    void adopt(const RvePoint &other)
    {
      const std::uint64_t commits = record.commits;
      rve = other.rve;
      record = other.record;
      record.commits = commits;
      rve_strain = other.rve_strain;
      tangent = committed_tangent = other.committed_tangent;
      tangent_valid = false;
      committed_stress = last_stress = other.committed_stress;
      last_increment = 0;
      rve_trial = frozen_trial = false;
      frozen_steps = behind_increments = 0;
      range.close();
    }

    /// How many increments' DEM steps a catch-up of @p gap takes at the loading rate of
    /// increments of @p step: at least one, at most one per converged step so far.
    unsigned int increments_for(const dealii::SymmetricTensor<2, dim> &gap, double step) const
    {
      const double n = step > 0 ? std::ceil(largest_component<dim>(gap) / step) : 1;
      return unsigned(std::clamp(n, 1.0, double(std::max<std::uint64_t>(record.commits, 1))));
    }

    /// plane strain: the third row and column stay zero
    static Mat3 to_cell(const dealii::SymmetricTensor<2, dim> &strain)
    {
      Mat3 dG = Mat3::Zero();
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          dG(i, j) = strain[i][j];
      return dG;
    }

    /// Applies the strain the frozen steps accumulated to the RVE (at the loading rate of the
    /// increments it stands for) and commits it; the frozen prediction of that state is
    /// checked (its error reported with the step). A failure refuses the step's increment.
    bool catch_up(std::string &reason)
    {
      const RveMaterialParameters &p = material.get_parameters();
      dem::rve::LoadSettings load = p.load;
      if (!(load.strain_rate > 0))
        load.steps *= behind_increments;
      try
      {
        const Mat3 sigma = rve.apply(to_cell(strain - rve_strain), load);
        if (!sigma.allFinite())
        {
          rve.rollback();
          return refuse(reason, "the stress is not finite (the frozen steps' strain caught up)");
        }
        material.count(rve.system().step_count() - record.dem_step,
                       rve.system().particles().size());
        rve.commit();
        record.dem_step = rve.system().step_count();
        const auto stress = in_plane(sigma);
        const double error = range.observe(strain, stress, tangent, p.adaptivity.tolerance);
        if (frozen_steps > 0) // a departed shared point's first state of its own predicts nothing
          catch_up_error = error;
        rve_strain = strain;
        frozen_steps = behind_increments = 0;
        tangent_valid = false;
        committed_stress = last_stress = stress;
        last_increment = 0;
        return true;
      }
      catch (const std::exception &e) // the RVE is back at its committed state
      {
        return refuse(reason, std::string("catching up the frozen steps' strain: ") + e.what());
      }
    }

    /// Whether the trial strain is answered by the elastic range's model, without DEM.
    bool may_freeze(const fem::EvaluationContext &context) const
    {
      const RveMaterialParameters &p = material.get_parameters();
      if (!(p.adaptivity.tolerance > 0) || cluster >= 0 || is_replica) // (shared: their own mode)
        return false;
      // once a step's iterate ran DEM, its later iterates do too: a point switching back and
      // forth at its range's edge would make the response Newton iterates on jump each time
      if (!p.adaptivity.enabled || rve_trial || frozen_steps >= p.adaptivity.max_frozen_steps ||
          !range.covers(trial_strain, p.adaptivity.extrapolate_unloading))
        return false;
      // healing at a time changes the sample in commit: it must be up to date then
      if (p.healing.trigger == RveHealingTrigger::time && record.healed == 0 &&
          context.time >= p.healing.time)
        return false;
      // the strain it will catch up with stays within what one increment may take
      if (p.max_strain_increment > 0)
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            if (std::abs(trial_strain[i][j] - rve_strain[i][j]) > p.max_strain_increment)
              return false;
      return true;
    }

    void rollback_rve()
    {
      rve.rollback();
      rve_trial = false;
      last_increment = 0;
      last_stress = committed_stress;
      tangent = committed_tangent;
    }

    bool refuse(std::string &reason, const std::string &why) const
    {
      reason = where(to_3d(location), dim) + ": " + why;
      return false;
    }

    void update_tangent()
    {
      const RveMaterialParameters &p = material.get_parameters();
      switch (p.tangent)
      {
      case RveTangent::elastic:
        tangent = material.elastic_tangent(sample);
        break;
      case RveTangent::contact_network:
        tangent = from_voigt_tangent<dim>(rve.tangent(dem::rve::TangentMethod::contact_network));
        break;
      case RveTangent::perturbation:
      {
        dem::rve::TangentSettings settings = p.perturbation;
        if (dim == 2) // plane strain: from_voigt_tangent reads the 11, 22 and 12 columns only
          settings.columns = {{true, true, false, false, false, true}};
        tangent =
            from_voigt_tangent<dim>(rve.tangent(dem::rve::TangentMethod::perturbation, settings));
        break;
      }
      case RveTangent::consistent: // of each iterate, by differentiate()
        return;
      }
      tangent_valid = true;
      committed_tangent = tangent;
    }

    /// The stresses of an increment with each of its components perturbed in turn.
    using Perturbed = std::array<dealii::SymmetricTensor<2, dim>, dim *(dim + 1) / 2>;

    /// Tangent = consistent, before the increment's own run: the stresses of the increment with
    /// consistent_strain added to each of its components, one run each from the committed state.
    Perturbed differentiate(const dealii::SymmetricTensor<2, dim> &increment)
    {
      const double h = material.get_parameters().consistent_strain;
      Perturbed perturbed;
      unsigned int c = 0;
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int l = k; l < dim; ++l, ++c)
        {
          dealii::SymmetricTensor<2, dim> e = increment;
          e[k][l] += h;
          perturbed[c] = in_plane(rve.apply(to_cell(e), material.get_parameters().load));
          material.count(rve.system().step_count() - record.dem_step,
                         rve.system().particles().size());
        }
      return perturbed;
    }

    /// ... and after it: dsigma_ij / deps_kl from the differences (an off-diagonal e[k][l] += h
    /// moves eps_kl and eps_lk both, so C_ijkl = dsigma_ij / 2h there).
    void finish_differences(const Perturbed &perturbed,
                            const dealii::SymmetricTensor<2, dim> &stress)
    {
      const double h = material.get_parameters().consistent_strain;
      unsigned int c = 0;
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int l = k; l < dim; ++l, ++c)
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = i; j < dim; ++j)
              tangent[i][j][k][l] = (perturbed[c][i][j] - stress[i][j]) / (k == l ? h : 2 * h);
    }

    /// Broyden: tangent += (dsigma - tangent : deps) (x) deps / (deps : deps), the change from
    /// the last iterate of this step (the committed state for the first).
    void update_secant(const dealii::SymmetricTensor<2, dim> &increment,
                       const dealii::SymmetricTensor<2, dim> &stress)
    {
      const dealii::SymmetricTensor<2, dim> de = increment - last_increment;
      const dealii::SymmetricTensor<2, dim> ds = stress - last_stress;
      const double norm = de * de;
      if (norm > 0)
        tangent += dealii::outer_product(ds - tangent * de, de) / norm;
      last_increment = increment;
      last_stress = stress;
    }

    /// The macro model's part of an RVE stress (plane strain: the in-plane components).
    static dealii::SymmetricTensor<2, dim> in_plane(const Mat3 &sigma)
    {
      dealii::SymmetricTensor<2, dim> s;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          s[i][j] = sigma(i, j);
      return s;
    }

    void write_snapshot(double time)
    {
      const unsigned int interval = material.get_parameters().snapshots.interval;
      if (snapshot < 0 || interval == 0 || (record.commits - 1) % interval != 0)
        return;
      const std::string folder = material.snapshot_folder(unsigned(snapshot));
      if (!pvd)
      {
        std::filesystem::create_directories(folder);
        pvd = std::make_unique<dem::io::PvdCollection>(folder + ".pvd");
      }
      char name[64];
      std::snprintf(name, sizeof name, "particles_%06llu.vtu",
                    (unsigned long long)(record.commits - 1));
      dem::io::write_particles_vtu(folder + "/" + name, rve.system().particles(),
                                   rve.system().contacts_per_particle());
      pvd->add(time, std::filesystem::path(folder).filename().string() + "/" + name);
    }

    const RveMaterial<dim> &material;
    dem::rve::MaterialPoint rve;
    std::size_t sample;
    dealii::Point<dim> location;
    CommittedRecord record;
    // adaptivity: the macro strain of the committed state, of the RVE's committed state (they
    // differ by the strain of the frozen steps since it last ran), the trial's
    dealii::SymmetricTensor<2, dim> strain, rve_strain, trial_strain;
    unsigned int frozen_steps = 0; ///< converged steps since the RVE last ran
    /// how many increments' DEM steps the RVE's catch-up to the macro strain stands for
    unsigned int behind_increments = 0;
    // shared points (shared_points.h): the cluster it follows (-1: its own RVE), whether it is
    // a cluster's replica, and its answer at the last commit (the check's)
    int cluster = -1;
    bool is_replica = false;
    dealii::SymmetricTensor<2, dim> answered_stress;
    ClusterRecord shared; ///< the cluster's, at the last commit
    static constexpr char kSharedTag[8] = {'s', 'h', 'a', 'r', 'e', 'd', '0', '1'};
    bool frozen_trial = false, rve_trial = false; ///< rve_trial: a DEM iterate left a trial
    dealii::SymmetricTensor<2, dim> trial_stress;
    ElasticRange<dim> range;
    double catch_up_error = -1; ///< of the frozen prediction checked this step; < 0: none
    double trial_stress_zz = 0;
    bool tangent_valid = false;
    dealii::SymmetricTensor<4, dim> tangent, committed_tangent;
    // the secant update's last iterate (strain increment from the committed state, stress)
    dealii::SymmetricTensor<2, dim> last_increment, last_stress, committed_stress;
    int snapshot = -1;
    std::unique_ptr<dem::io::PvdCollection> pvd;
  };
} // namespace fe2dem::coupling::detail
