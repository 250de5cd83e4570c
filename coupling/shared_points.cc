#include "shared_points.h"

#include "rve_point.h"

#include <deal.II/base/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

namespace fe2dem::coupling
{
  using detail::RvePoint;

  namespace
  {
    template <int dim>
    RvePoint<dim> &point_of(const fem::EvaluationRequest<dim> &r)
    {
      return static_cast<RvePoint<dim> &>(*r.point);
    }
  } // namespace

  double reach_after_check(const double gap, const double error, const double tolerance)
  {
    if (!(error >= 0))
      return 0;
    constexpr double most = 4; // no evidence beyond a few times the checked gap
    return error > 0 ? std::min(most * gap, gap * std::sqrt(tolerance / error)) : most * gap;
  }

  template <int dim>
  struct SharedPoints<dim>::Cluster
  {
    std::unique_ptr<RvePoint<dim>> replica; ///< null: no member on this rank
    ClusterRecord record;
    dealii::SymmetricTensor<2, dim> centre; ///< this iterate's
    fem::MaterialResponse<dim> response;    ///< the replica's at the centre
    std::string reason;
    bool accepted = true;
    bool pending = false; ///< the replica holds a trial no commit or rollback took yet
    bool healed = false;  ///< at its last commit
    /// formed in this try of the step by members that left one cluster (its replica is made
    /// anew at every iterate until its first commit); its own leavers run their own RVEs
    bool fresh = false;
    int offspring = -1; ///< the cluster its leavers of this try join; -1: none yet
    int owner = -1;     ///< the rank that runs its replica; -1: no member anywhere
  };

  template <int dim>
  SharedPoints<dim>::SharedPoints(const RveMaterial<dim> &material, MPI_Comm comm)
      : material(material)
      , comm(comm)
  {
    MPI_Comm_rank(comm, &rank);
  }

  template <int dim>
  SharedPoints<dim>::~SharedPoints() = default;

  template <int dim>
  void SharedPoints<dim>::build(const std::vector<fem::EvaluationRequest<dim>> &batch)
  {
    int size = int(2 * material.samples().size());
    for (const auto &r : batch)
      size = std::max(size, point_of(r).member_of() + 1);
    MPI_Allreduce(MPI_IN_PLACE, &size, 1, MPI_INT, MPI_MAX, comm);
    clusters.resize(std::size_t(size));
    // every member holds its cluster's committed state and record, after a restart too (the
    // owners make their replicas from them in assign)
    for (const auto &r : batch)
      if (const RvePoint<dim> &p = point_of(r); p.member_of() >= 0)
        clusters[std::size_t(p.member_of())].record = p.cluster_record();
  }

  template <int dim>
  template <class StrainOf>
  std::vector<dealii::SymmetricTensor<2, dim>>
  SharedPoints<dim>::midranges(const std::vector<fem::EvaluationRequest<dim>> &batch,
                               const StrainOf &strain_of) const
  {
    constexpr unsigned int m = dealii::SymmetricTensor<2, dim>::n_independent_components;
    const std::size_t n = clusters.size();
    std::vector<double> low(n * m, std::numeric_limits<double>::infinity()),
        high(n * m, -std::numeric_limits<double>::infinity());
    for (const auto &r : batch)
      if (const RvePoint<dim> &p = point_of(r); p.member_of() >= 0)
      {
        const dealii::SymmetricTensor<2, dim> e = strain_of(p, r);
        for (unsigned int k = 0; k < m; ++k)
        {
          double &lo = low[std::size_t(p.member_of()) * m + k];
          double &hi = high[std::size_t(p.member_of()) * m + k];
          lo = std::min(lo, e.access_raw_entry(k));
          hi = std::max(hi, e.access_raw_entry(k));
        }
      }
    MPI_Allreduce(MPI_IN_PLACE, low.data(), int(low.size()), MPI_DOUBLE, MPI_MIN, comm);
    MPI_Allreduce(MPI_IN_PLACE, high.data(), int(high.size()), MPI_DOUBLE, MPI_MAX, comm);
    std::vector<dealii::SymmetricTensor<2, dim>> centres(n);
    for (std::size_t c = 0; c < n; ++c)
      for (unsigned int k = 0; k < m; ++k)
        centres[c].access_raw_entry(k) = 0.5 * (low[c * m + k] + high[c * m + k]);
    return centres;
  }

  template <int dim>
  double SharedPoints<dim>::excess(const RvePoint<dim> &p,
                                   const dealii::SymmetricTensor<2, dim> &increment) const
  {
    const Cluster &c = clusters[std::size_t(p.member_of())];
    if (std::isinf(c.record.reach)) // no check yet
      return 0;
    const double gap = largest_component<dim>(p.committed_strain() + increment - c.centre);
    return gap > 0 ? gap / (c.record.reach * largest_component<dim>(c.centre)) : 0;
  }

  template <int dim>
  std::vector<std::size_t>
  SharedPoints<dim>::assign(const fem::EvaluationContext &context,
                            const std::vector<fem::EvaluationRequest<dim>> &batch,
                            std::vector<std::size_t> &own)
  {
    if (clusters.empty())
      build(batch);
    // a new step, or a new try of one after a cut (the context is the same on every rank)
    if (!(context.time == checked_time && context.time_step == checked_step))
    {
      for (Cluster &c : clusters)
      {
        c.fresh = false;
        c.offspring = -1;
      }
      check(batch);
      checked_time = context.time;
      checked_step = context.time_step;
    }
    for (;;)
    {
      // the centres of the members' trial strains
      const std::size_t n = clusters.size();
      const std::vector<dealii::SymmetricTensor<2, dim>> centres =
          midranges(batch, [](const RvePoint<dim> &p, const fem::EvaluationRequest<dim> &r)
                    { return p.committed_strain() + r.strain_increment; });
      for (std::size_t c = 0; c < n; ++c)
        clusters[c].centre = centres[c];
      // the member farthest beyond its cluster's reach leaves (the smallest position key among
      // equals), one a round: the centre then moves towards the members that stay
      double worst = 0;
      for (const auto &r : batch)
        if (const RvePoint<dim> &p = point_of(r); p.member_of() >= 0)
          worst = std::max(worst, excess(p, r.strain_increment));
      MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, comm);
      if (!(worst > 1))
        break;
      std::uint64_t key = std::numeric_limits<std::uint64_t>::max();
      RvePoint<dim> *leaving = nullptr;
      for (const auto &r : batch)
        if (RvePoint<dim> &p = point_of(r); p.member_of() >= 0 &&
                                            excess(p, r.strain_increment) == worst &&
                                            material.position_key(p.position()) < key)
        {
          key = material.position_key(p.position());
          leaving = &p;
        }
      std::uint64_t first = key;
      MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_UINT64_T, MPI_MIN, comm);
      const bool mine = leaving && key == first;
      int from = mine ? leaving->member_of() : -1;
      MPI_Allreduce(MPI_IN_PLACE, &from, 1, MPI_INT, MPI_MAX, comm);
      // it joins the cluster of this try's leavers of its cluster (made now if it is the first),
      // or, leaving a cluster made in this try, runs its own RVE
      if (clusters[std::size_t(from)].fresh)
      {
        if (mine)
          leaving->leave_cluster(clusters[std::size_t(from)].record.step);
        continue;
      }
      if (clusters[std::size_t(from)].offspring < 0)
      {
        clusters.emplace_back();
        clusters.back().record = clusters[std::size_t(from)].record;
        clusters.back().fresh = true;
        clusters[std::size_t(from)].offspring = int(clusters.size() - 1);
      }
      if (mine)
        leaving->move_to(std::size_t(clusters[std::size_t(from)].offspring));
    }
    // A cluster must serve at least as many members as its replica costs runs per iterate (its
    // consistent tangent: one more per strain component); below that they run their own RVEs.
    constexpr int runs = 1 + int(dealii::SymmetricTensor<2, dim>::n_independent_components);
    std::vector<int> members(clusters.size(), 0);
    for (const auto &r : batch)
      if (const int c = point_of(r).member_of(); c >= 0)
        ++members[std::size_t(c)];
    MPI_Allreduce(MPI_IN_PLACE, members.data(), int(members.size()), MPI_INT, MPI_SUM, comm);
    for (const auto &r : batch)
      if (RvePoint<dim> &p = point_of(r);
          p.member_of() >= 0 && members[std::size_t(p.member_of())] < runs)
        p.leave_cluster(clusters[std::size_t(p.member_of())].record.step);
    // One rank runs each cluster's replica and sends its answer and committed state to the
    // others: among the ranks that hold members, the one with the least work so far (its own
    // points' RVE runs per iterate, then the replicas given to it, in cluster order), so that
    // the replicas' work is neither repeated nor piled on one rank.
    const std::size_t n = clusters.size();
    int ranks = 1;
    MPI_Comm_size(comm, &ranks);
    std::vector<int> holds(n, 0), held(n * std::size_t(ranks));
    int own_points = 0;
    for (const auto &r : batch)
      if (const int c = point_of(r).member_of(); c >= 0)
        holds[std::size_t(c)] = 1;
      else
        ++own_points;
    MPI_Allgather(holds.data(), int(n), MPI_INT, held.data(), int(n), MPI_INT, comm);
    std::vector<int> work(static_cast<std::size_t>(ranks));
    MPI_Allgather(&own_points, 1, MPI_INT, work.data(), 1, MPI_INT, comm);
    const int own_runs = material.get_parameters().tangent == RveTangent::consistent ? runs : 1;
    for (int &w : work)
      w *= own_runs;
    for (std::size_t c = 0; c < n; ++c)
    {
      int &owner = clusters[c].owner;
      owner = -1;
      for (int r = 0; r < ranks; ++r)
        if (held[std::size_t(r) * n + c] &&
            (owner < 0 || work[std::size_t(r)] < work[std::size_t(owner)]))
          owner = r;
      if (owner >= 0)
        work[std::size_t(owner)] += runs;
      if (owner != rank || clusters[c].fresh)
        clusters[c].replica.reset();
    }
    // The replicas this rank runs from its members' shared state: a new owner's, and those of
    // this try's new clusters, made at every iterate (their members change), each first running
    // to the centre of their committed strains (the ranks' common centre).
    const std::vector<dealii::SymmetricTensor<2, dim>> committed =
        midranges(batch, [](const RvePoint<dim> &p, const fem::EvaluationRequest<dim> &)
                  { return p.committed_strain(); });
    for (const auto &r : batch)
      if (const RvePoint<dim> &p = point_of(r); p.member_of() >= 0)
        if (Cluster &c = clusters[std::size_t(p.member_of())]; c.owner == rank && !c.replica)
        {
          c.replica = std::make_unique<RvePoint<dim>>(material, p.sample_index(), p.position());
          c.replica->become_replica_of(p);
          if (c.fresh)
            c.replica->start_behind(committed[std::size_t(p.member_of())], c.record.step);
        }
    own.clear();
    here.clear();
    for (std::size_t i = 0; i < batch.size(); ++i)
      if (point_of(batch[i]).member_of() >= 0)
        here.push_back(&point_of(batch[i]));
      else
        own.push_back(i);
    std::vector<std::size_t> running;
    for (std::size_t c = 0; c < n; ++c)
      if (clusters[c].owner == rank)
        running.push_back(c);
    return running;
  }

  template <int dim>
  void SharedPoints<dim>::check(const std::vector<fem::EvaluationRequest<dim>> &batch)
  {
    const std::size_t n = clusters.size();
    // the member farthest from its cluster's centre (the smallest position key among equals)
    std::vector<double> farthest(n, 0.0);
    for (const auto &r : batch)
      if (const RvePoint<dim> &p = point_of(r); p.member_of() >= 0)
      {
        double &f = farthest[std::size_t(p.member_of())];
        f = std::max(f, largest_component<dim>(p.gap()));
      }
    MPI_Allreduce(MPI_IN_PLACE, farthest.data(), int(n), MPI_DOUBLE, MPI_MAX, comm);
    std::vector<std::uint64_t> key(n, std::numeric_limits<std::uint64_t>::max());
    std::vector<RvePoint<dim> *> checked(n, nullptr);
    for (const auto &r : batch)
      if (RvePoint<dim> &p = point_of(r); p.member_of() >= 0)
      {
        const std::size_t c = std::size_t(p.member_of());
        const std::uint64_t k = material.position_key(p.position());
        if (farthest[c] > 0 && largest_component<dim>(p.gap()) == farthest[c] && k < key[c])
        {
          key[c] = k;
          checked[c] = &p;
        }
      }
    std::vector<std::uint64_t> first(key);
    MPI_Allreduce(MPI_IN_PLACE, first.data(), int(n), MPI_UINT64_T, MPI_MIN, comm);
    std::vector<std::size_t> mine;
    for (std::size_t c = 0; c < n; ++c)
      if (checked[c] && key[c] == first[c])
        mine.push_back(c);
    std::vector<double> error(n, -2); // -2: checked on another rank (or not at all)
    const double tolerance = material.get_parameters().adaptivity.tolerance;
    dealii::parallel::apply_to_subranges(
        std::size_t(0), mine.size(),
        [&](const std::size_t begin, const std::size_t end)
        {
          for (std::size_t k = begin; k < end; ++k)
            error[mine[k]] = checked[mine[k]]->check(tolerance, clusters[mine[k]].record.step);
        },
        1);
    MPI_Allreduce(MPI_IN_PLACE, error.data(), int(n), MPI_DOUBLE, MPI_MAX, comm);
    // relative to the cluster's strain (under proportional loading the gaps grow with it),
    // which every member's RVE holds
    std::vector<double> scale(n, 0.0);
    for (const auto &r : batch)
      if (const RvePoint<dim> &p = point_of(r); p.member_of() >= 0)
        scale[std::size_t(p.member_of())] = largest_component<dim>(p.committed_strain() - p.gap());
    MPI_Allreduce(MPI_IN_PLACE, scale.data(), int(n), MPI_DOUBLE, MPI_MAX, comm);
    for (std::size_t c = 0; c < n; ++c)
      if (farthest[c] > 0)
      {
        clusters[c].record.reach =
            reach_after_check(farthest[c], error[c], tolerance) / std::max(scale[c], 1e-300);
        largest_error = std::max(largest_error, error[c]);
      }
  }

  template <int dim>
  void SharedPoints<dim>::run(const std::size_t c, const fem::EvaluationContext &context)
  {
    Cluster &k = clusters[c];
    k.accepted = k.replica->evaluate(context, k.centre - k.replica->committed_strain(), k.response,
                                     k.reason);
    k.pending = true;
  }

  template <int dim>
  void SharedPoints<dim>::answer(const std::vector<fem::EvaluationRequest<dim>> &batch,
                                 std::vector<char> &accepted, std::vector<std::string> &reasons)
  {
    constexpr unsigned int m = dealii::SymmetricTensor<2, dim>::n_independent_components;
    constexpr unsigned int t = dealii::SymmetricTensor<4, dim>::n_independent_components;
    for (Cluster &c : clusters)
      if (c.owner >= 0)
      {
        std::array<double, 1 + m + t> packed{};
        if (c.owner == rank)
        {
          packed[0] = c.accepted ? 1 : 0;
          for (unsigned int k = 0; k < m; ++k)
            packed[1 + k] = c.response.stress.access_raw_entry(k);
          for (unsigned int k = 0; k < t; ++k)
            packed[1 + m + k] = c.response.tangent.access_raw_entry(k);
        }
        MPI_Bcast(packed.data(), int(packed.size()), MPI_DOUBLE, c.owner, comm);
        c.accepted = packed[0] != 0;
        for (unsigned int k = 0; k < m; ++k)
          c.response.stress.access_raw_entry(k) = packed[1 + k];
        for (unsigned int k = 0; k < t; ++k)
          c.response.tangent.access_raw_entry(k) = packed[1 + m + k];
        if (!c.accepted)
          broadcast(c.reason, c.owner);
      }
    for (std::size_t i = 0; i < batch.size(); ++i)
      if (RvePoint<dim> &p = point_of(batch[i]); p.member_of() >= 0)
      {
        const Cluster &c = clusters[std::size_t(p.member_of())];
        p.follow(c.response, c.centre, batch[i].strain_increment, *batch[i].response);
        accepted[i] = c.accepted;
        reasons[i] = c.reason;
      }
  }

  template <int dim>
  bool SharedPoints<dim>::commit(const std::size_t c, const fem::EvaluationContext &context)
  {
    Cluster &k = clusters[c];
    if (k.owner == rank && k.pending)
    {
      const dealii::SymmetricTensor<2, dim> before = k.replica->committed_strain();
      k.healed = k.replica->commit(context);
      k.record.step = largest_component<dim>(k.replica->committed_strain() - before);
      k.pending = false;
    }
    return k.healed;
  }

  template <int dim>
  bool SharedPoints<dim>::finish_commit(const fem::EvaluationContext &context)
  {
    bool healed = false;
    for (std::size_t c = 0; c < clusters.size(); ++c)
      if (Cluster &k = clusters[c]; k.owner >= 0)
      {
        // whether it healed, the cluster's record, the replica's committed state
        std::string state;
        if (k.owner == rank)
        {
          std::ostringstream out(std::ios::binary);
          out.put(k.healed ? 1 : 0);
          out.write(reinterpret_cast<const char *>(&k.record), sizeof k.record);
          k.replica->save_replica(out);
          state = out.str();
        }
        broadcast(state, k.owner);
        healed = healed || state[0] != 0;
        std::memcpy(&k.record, state.data() + 1, sizeof k.record);
        std::vector<RvePoint<dim> *> members;
        for (RvePoint<dim> *p : here)
          if (p->member_of() == int(c))
            members.push_back(p);
        if (members.empty())
          continue;
        // every rank alike, the owner too: from the state sent
        std::istringstream in(state.substr(1 + sizeof k.record), std::ios::binary);
        RvePoint<dim> replica(material, members.front()->sample_index(),
                              members.front()->position());
        replica.load_replica(in);
        for (RvePoint<dim> *p : members)
          p->take_cluster_state(replica, k.record, context.time);
      }
    return healed;
  }

  template <int dim>
  void SharedPoints<dim>::broadcast(std::string &text, const int root) const
  {
    unsigned long size = text.size();
    MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, root, comm);
    text.resize(size);
    MPI_Bcast(text.data(), int(size), MPI_CHAR, root, comm);
  }

  template <int dim>
  void SharedPoints<dim>::rollback(const std::size_t c)
  {
    Cluster &k = clusters[c];
    if (k.owner == rank && k.pending)
      k.replica->rollback();
    k.pending = false;
  }

  template <int dim>
  double SharedPoints<dim>::take_largest_error()
  {
    const double e = largest_error;
    largest_error = -1;
    return e;
  }

  template <int dim>
  unsigned int SharedPoints<dim>::replicas() const
  {
    return unsigned(std::count_if(clusters.begin(), clusters.end(),
                                  [](const Cluster &c) { return c.owner >= 0; }));
  }

  template class SharedPoints<2>;
  template class SharedPoints<3>;
} // namespace fe2dem::coupling
