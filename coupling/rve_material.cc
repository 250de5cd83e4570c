#include "rve_material.h"

#include "collective.h"
#include "rve_point.h"

#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parallel.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace fe2dem::coupling
{
  using detail::RvePoint;

  template <int dim>
  dealii::SymmetricTensor<4, dim> from_voigt_tangent(const dem::rve::Matrix6 &C)
  {
    // With engineering shears in the Voigt strain, C_ijkl = C_IJ for every index pair: the
    // contraction C : eps counts eps_kl and eps_lk, as the Voigt product counts 2 eps_kl.
    constexpr int voigt[3][3] = {{0, 5, 4}, {5, 1, 3}, {4, 3, 2}};
    dealii::SymmetricTensor<4, dim> t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int l = k; l < dim; ++l)
            t[i][j][k][l] = C(voigt[i][j], voigt[k][l]);
    return t;
  }

  namespace
  {
    /// The parameter a sample's contact law contradicts, or empty.
    std::string contradiction(const dem::ContactParameters &want,
                              const dem::ContactParameters &have)
    {
      std::ostringstream s;
      s.precision(17);
      auto check = [&](const char *name, double a, double b)
      {
        if (a != b && s.tellp() == 0)
          s << "Contact/" << name << " = " << a << " but the sample has " << b;
      };
      check("k1", want.k1, have.k1);
      check("k2", want.k2_max, have.k2_max);
      check("phi_f", want.phi_f, have.phi_f);
      check("gamma", want.gamma, have.gamma);
      for (auto [name, a, b] : {std::tuple{"Sliding", &want.sliding, &have.sliding},
                                {"Rolling", &want.rolling, &have.rolling},
                                {"Torsion", &want.torsion, &have.torsion}})
      {
        check((std::string(name) + " stiffness").c_str(), a->k, b->k);
        check((std::string(name) + " viscosity").c_str(), a->gamma, b->gamma);
        check((std::string(name) + " friction").c_str(), a->mu, b->mu);
      }
      return s.str();
    }
  } // namespace

  template <int dim>
  RveMaterial<dim>::RveMaterial(const RveMaterialParameters &p, const fem::MaterialContext &context)
      : parameters(p)
      , region(p.healing.region, "Material/RVE/Healing/Region")
      , context(context)
      , threads(p.threads)
  {
    if (threads == 0)
    {
      // the cores of this machine shared by the ranks on it
      MPI_Comm node;
      MPI_Comm_split_type(context.comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
      int ranks_here = 1;
      MPI_Comm_size(node, &ranks_here);
      MPI_Comm_free(&node);
      threads = std::max(1u, std::thread::hardware_concurrency() / unsigned(ranks_here));
    }
    const std::vector<SampleFile> files =
        provide_samples(p.samples, std::filesystem::current_path().string(),
                        context.output_directory, context.comm);
    std::string error;
    for (const SampleFile &f : files)
      try
      {
        dem::rve::MaterialPoint sample = [&]
        {
          try
          {
            return dem::rve::MaterialPoint::load(f.file);
          }
          catch (const std::exception &e)
          {
            throw std::runtime_error(
                "Material/RVE/Sample: '" + f.file + "' cannot be used: " + e.what() +
                " (a sample must be a prepared periodic material point, e.g. a file of "
                "OUTPUT/samples/ written by fe2dem curves or by Source = prepare)");
          }
        }();
        if (!p.samples.prepare)
          if (const std::string c =
                  contradiction(p.samples.recipe.scene.pair_contact, sample.scene().pair_contact);
              !c.empty())
            throw std::runtime_error("Material/RVE: the sample '" + f.file +
                                     "' contradicts the contact law of the RVE section: " + c +
                                     " (set Material/RVE/Contact as the sample was prepared, "
                                     "or use samples of this law)");
        // an adhesion the sample's time step cannot integrate is refused now, not mid-run
        auto adhesion = [&](dem::rve::MaterialPoint &point, double kc, const char *parameter)
        {
          try
          {
            point.set_adhesion(kc);
          }
          catch (const std::exception &e)
          {
            throw std::runtime_error(std::string("Material/RVE/") + parameter + " = " +
                                     std::to_string(kc) + " with the sample '" + f.file +
                                     "': " + e.what());
          }
        };
        if (p.adhesion >= 0)
        {
          adhesion(sample, p.adhesion, "Adhesion");
          sample.commit();
        }
        if (p.healing.trigger != RveHealingTrigger::none)
        {
          dem::rve::MaterialPoint healed = sample;
          adhesion(healed, p.healing.adhesion, "Healing/Adhesion");
        }
        prototype_variables.push_back(sample.internal_variables());
        elastic_tangents.push_back(
            from_voigt_tangent<dim>(sample.tangent(dem::rve::TangentMethod::contact_network)));
        prototypes.push_back(std::move(sample));
      }
      catch (const std::exception &e)
      {
        error = e.what();
        break;
      }
    throw_on_any_rank(error, context.comm);
    if (p.adaptivity.enabled && p.adaptivity.sharing)
      shared = std::make_unique<SharedPoints<dim>>(*this, context.comm);
  }

  template <int dim>
  std::uint64_t RveMaterial<dim>::position_key(const dealii::Point<dim> &x) const
  {
    // splitmix64 over the position rounded to 1e-9 of its magnitude scale: the same point
    // computed on another partition (bit-identical anyway) or after a restart maps alike.
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (unsigned int d = 0; d < dim; ++d)
    {
      const double q = std::nearbyint(x[d] * 1e9);
      std::uint64_t bits;
      std::memcpy(&bits, &q, sizeof bits);
      h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
      h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
      h ^= h >> 31;
    }
    return h;
  }

  template <int dim>
  std::size_t RveMaterial<dim>::sample_of(const dealii::Point<dim> &x) const
  {
    return std::size_t(position_key(x) % prototypes.size());
  }

  template <int dim>
  std::unique_ptr<fem::MaterialPoint<dim>>
  RveMaterial<dim>::create_point(const fem::PointSite<dim> &site) const
  {
    const std::size_t s = sample_of(site.location);
    auto point = std::make_unique<RvePoint<dim>>(*this, s, site.location);
    if (shared) // every point starts in its sample's cluster: their states are equal
      point->join(shared->cluster_of(s, region.contains(site.location)));
    return point;
  }

  template <int dim>
  fem::TangentKind RveMaterial<dim>::tangent_kind() const
  {
    switch (parameters.tangent)
    {
    case RveTangent::perturbation:
    case RveTangent::consistent:
      return fem::TangentKind::consistent;
    case RveTangent::contact_network:
      return fem::TangentKind::secant;
    case RveTangent::elastic:
      break;
    }
    return fem::TangentKind::elastic;
  }

  template <int dim>
  std::vector<std::string> RveMaterial<dim>::internal_variable_names() const
  {
    std::vector<std::string> names = dem::rve::InternalVariables::names();
    if (dim == 2)
      names.push_back("stress_zz");
    names.push_back("healed");
    names.push_back("sample");
    if (parameters.adaptivity.enabled)
    {
      names.push_back("mode"); // 1: DEM at the last converged step, 0: frozen
      names.push_back("frozen_steps");
    }
    return names;
  }

  template <int dim>
  void RveMaterial<dim>::select_snapshot_points(
      const std::vector<fem::EvaluationRequest<dim>> &batch) const
  {
    snapshots_selected = true;
    int rank = 0;
    MPI_Comm_rank(context.comm, &rank);
    for (unsigned int k = 0; k < parameters.snapshots.positions.size(); ++k)
    {
      dealii::Point<dim> target;
      for (unsigned int d = 0; d < dim; ++d)
        target[d] = parameters.snapshots.positions[k][d];
      struct
      {
        double distance;
        int rank;
      } mine{std::numeric_limits<double>::max(), rank}, best;
      RvePoint<dim> *nearest = nullptr;
      for (const auto &r : batch)
      {
        auto *point = static_cast<RvePoint<dim> *>(r.point);
        const double distance = point->position().distance(target);
        if (distance < mine.distance)
        {
          mine.distance = distance;
          nearest = point;
        }
      }
      MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, context.comm);
      if (best.rank == rank && nearest)
        nearest->show_as_snapshot(k);
    }
  }

  template <int dim>
  fem::BatchStatus
  RveMaterial<dim>::evaluate(const fem::EvaluationContext &context,
                             const std::vector<fem::EvaluationRequest<dim>> &batch) const
  {
    if (!snapshots_selected)
      select_snapshot_points(batch);
    dealii::Timer timer;
    // deal.II's thread limit is global, and some of its algorithms take another path with more
    // than one thread (FEValues, for one: fem/fresh_mapping.h); the batch alone gets the RVE
    // threads, the macro solver keeps its own.
    const unsigned int solver_threads = dealii::MultithreadInfo::n_threads();
    dealii::MultithreadInfo::set_thread_limit(threads);
    std::vector<std::string> reasons(batch.size());
    std::vector<char> accepted(batch.size(), 1);
    // the entries that run their own RVE, then the clusters' replicas (shared points)
    std::vector<std::size_t> own(batch.size()), replicas;
    std::iota(own.begin(), own.end(), std::size_t(0));
    if (shared)
      replicas = shared->assign(context, batch, own);
    // One task per RVE (grain 1): RVEs are long and of unequal cost.
    dealii::parallel::apply_to_subranges(
        std::size_t(0), own.size() + replicas.size(),
        [&](const std::size_t begin, const std::size_t end)
        {
          for (std::size_t k = begin; k < end; ++k)
            if (k < own.size())
            {
              const std::size_t i = own[k];
              accepted[i] = batch[i].point->evaluate(context, batch[i].strain_increment,
                                                     *batch[i].response, reasons[i]);
            }
            else
              shared->run(replicas[k - own.size()], context);
        },
        1);
    dealii::MultithreadInfo::set_thread_limit(solver_threads);
    const double seconds = timer.wall_time(); // (before the replicas' answers arrive: idle time)
    if (shared)
      shared->answer(batch, accepted, reasons);
    evaluation_seconds += seconds;
    // the ranks wait for the slowest one's RVEs before the solver goes on: its idle time
    double slowest = 0;
    MPI_Allreduce(&seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, this->context.comm);
    idle_seconds += slowest - seconds;
    fem::BatchStatus status;
    for (std::size_t i = 0; i < batch.size() && status.accepted; ++i)
      if (!accepted[i])
        status = {false, reasons[i]};
    return status;
  }

  template <int dim>
  bool RveMaterial<dim>::finish_commit(const fem::EvaluationContext &context)
  {
    return shared && shared->finish_commit(context);
  }

  template <int dim>
  void RveMaterial<dim>::count(const std::uint64_t steps, const std::uint64_t particles) const
  {
    ++updates;
    dem_steps += steps;
    particle_steps += steps * particles;
  }

  template <int dim>
  void RveMaterial<dim>::count_commit(const bool frozen, const double frozen_error) const
  {
    ++(frozen ? frozen_commits : dem_commits);
    largest_frozen_error = std::max(largest_frozen_error, frozen_error);
  }

  template <int dim>
  RveStatistics RveMaterial<dim>::statistics() const
  {
    return {updates.load(),     dem_steps.load(),      particle_steps.load(), evaluation_seconds,
            dem_commits.load(), frozen_commits.load(), shared_commits.load(), largest_frozen_error};
  }

  template <int dim>
  std::string RveMaterial<dim>::step_report() const
  {
    const RveStatistics s = statistics();
    double local[4] = {double(s.dem_commits - reported.dem_commits),
                       double(s.frozen_commits - reported.frozen_commits),
                       double(s.particle_steps - reported.particle_steps),
                       double(s.shared_commits - reported.shared_commits)},
           sum[4], error = 0, shared_error = shared ? shared->take_largest_error() : -1;
    MPI_Allreduce(local, sum, 4, MPI_DOUBLE, MPI_SUM, context.comm);
    MPI_Allreduce(&s.largest_frozen_error, &error, 1, MPI_DOUBLE, MPI_MAX, context.comm);
    const unsigned int replicas = shared ? shared->replicas() : 0;
    reported = s;
    largest_frozen_error = -1;
    std::ostringstream out;
    out.precision(3);
    out << "RVEs: ";
    if (parameters.adaptivity.enabled)
      out << sum[0] << " DEM, " << sum[1] << " frozen"
          << (shared ? ", " + std::to_string(std::uint64_t(sum[3])) + " shared by " +
                           std::to_string(replicas) + " RVEs"
                     : std::string())
          << "; ";
    out << sum[2] << " particle-steps (this step and its cut tries)";
    if (error >= 0)
      out << "; frozen predictions checked by DEM: largest stress error " << error;
    // the check after the step before this one's (shared points)
    if (shared_error >= 0)
      out << "; shared answers checked by DEM: largest stress error " << shared_error;
    return out.str();
  }

  template <int dim>
  std::string RveMaterial<dim>::snapshot_folder(const unsigned int index) const
  {
    return context.output_directory + "/rve_snapshots/point_" + std::to_string(index);
  }

  template <int dim>
  std::string RveMaterial<dim>::summary() const
  {
    const RveStatistics s = statistics();
    double local[7] = {double(s.updates),       double(s.dem_steps),   double(s.particle_steps),
                       s.evaluation_seconds,    double(s.dem_commits), double(s.frozen_commits),
                       double(s.shared_commits)},
           sum[7], slowest = 0;
    MPI_Allreduce(local, sum, 7, MPI_DOUBLE, MPI_SUM, context.comm);
    MPI_Allreduce(&s.evaluation_seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, context.comm);
    std::ostringstream out;
    out.precision(3);
    out << "RVEs: " << sum[0] << " updates, " << (sum[0] > 0 ? sum[1] / sum[0] : 0)
        << " DEM steps each, " << sum[2] << " particle-steps in " << slowest
        << " s of RVE evaluation (slowest rank): " << (slowest > 0 ? sum[2] / slowest : 0)
        << " particle-steps/s";
    if (parameters.adaptivity.enabled)
      out << "; point-steps by DEM " << sum[4] << ", frozen " << sum[5]
          << (shared ? ", shared " + std::to_string(std::uint64_t(sum[6])) : std::string());
    int ranks = 1;
    MPI_Comm_size(context.comm, &ranks);
    if (ranks > 1)
    {
      // idle: waiting for the slowest rank's RVEs, as a share of the RVE evaluation's wall time
      // and each rank's share of the particle-steps: the imbalance of the work itself, which
      // the machine's noise does not blur
      std::vector<double> gathered(2 * ranks);
      const double mine = s.evaluation_seconds + idle_seconds;
      const double own[2] = {mine > 0 ? idle_seconds / mine : 0,
                             sum[2] > 0 ? double(s.particle_steps) / sum[2] : 0};
      MPI_Gather(own, 2, MPI_DOUBLE, gathered.data(), 2, MPI_DOUBLE, 0, context.comm);
      out << "; idle per rank (waiting for the slowest RVEs):";
      for (int r = 0; r < ranks; ++r)
        out << (r ? ", " : " ") << 100 * gathered[2 * r] << " %";
      out << "; particle-steps per rank:";
      for (int r = 0; r < ranks; ++r)
        out << (r ? ", " : " ") << 100 * gathered[2 * r + 1] << " %";
    }
    return out.str();
  }

  template dealii::SymmetricTensor<4, 2> from_voigt_tangent<2>(const dem::rve::Matrix6 &);
  template dealii::SymmetricTensor<4, 3> from_voigt_tangent<3>(const dem::rve::Matrix6 &);
  template class RveMaterial<2>;
  template class RveMaterial<3>;
} // namespace fe2dem::coupling
