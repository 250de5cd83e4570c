// The FE^2 coupling's overhead (docs/fe2.md, "Cost"): the same K RVEs of one prepared sample take
// the same increments through the RVE material (batch evaluate + commit: tensor conversions, the
// committed state's tangent and internal variables, the batch's bookkeeping) and as standalone
// dem::rve::MaterialPoint (apply + commit), on one thread, interleaved over several rounds.
// A benchmark-style report, not a test.
//   fe2_overhead SAMPLE.h5 [--points K] [--steps S] [--rounds R] [--tangent contact network|elastic]
// SAMPLE.h5: a prepared periodic sample, e.g. output/fe2/samples/n200_seed1_*.h5 of run.sh.
#include "coupling/rve_material.h"

#include <deal.II/base/mpi.h>

#include <ctime>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace fe2dem;

namespace
{
  /// CPU time of this thread: the machine is shared, and one thread does all the work here.
  double cpu_seconds()
  {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: fe2_overhead SAMPLE.h5 [--points K] [--steps S] [--rounds R] "
                         "[--tangent contact network|elastic]\n");
    return 2;
  }
  unsigned int points = 16, steps = 500, rounds = 6;
  std::string tangent = "contact network";
  for (int a = 2; a + 1 < argc; a += 2)
  {
    const std::string key = argv[a];
    if (key == "--points")
      points = std::stoul(argv[a + 1]);
    else if (key == "--steps")
      steps = std::stoul(argv[a + 1]);
    else if (key == "--rounds")
      rounds = std::stoul(argv[a + 1]);
    else if (key == "--tangent")
      tangent = argv[a + 1];
  }
  const dem::rve::MaterialPoint sample = dem::rve::MaterialPoint::load(argv[1]);
  coupling::RveMaterialParameters p;
  p.samples.prepare = false;
  p.samples.files = {argv[1]};
  p.samples.recipe.scene.pair_contact = sample.scene().pair_contact;
  p.load.steps = steps;
  p.threads = 1;
  p.tangent = tangent == "elastic" ? coupling::RveTangent::elastic
                                   : coupling::RveTangent::contact_network;
  const coupling::RveMaterial<3> material(p, {MPI_COMM_SELF, "/tmp"});

  std::vector<std::unique_ptr<fem::MaterialPoint<3>>> coupled;
  std::vector<dem::rve::MaterialPoint> standalone(points, sample);
  std::vector<fem::MaterialResponse<3>> responses(points);
  std::vector<fem::EvaluationRequest<3>> batch;
  dealii::SymmetricTensor<2, 3> increment;
  increment[0][0] = -1e-4;
  dem::Mat3 dG = dem::Mat3::Zero();
  dG(0, 0) = -1e-4;
  for (unsigned int q = 0; q < points; ++q)
  {
    coupled.push_back(material.create_point({dealii::Point<3>(q, 0, 0), 1.0}));
    batch.push_back({coupled.back().get(), increment, &responses[q]});
  }
  const std::size_t n = sample.system().particles().size();
  std::printf("%u RVEs of %zu spheres, %u steps per increment, tangent %s, one thread\n", points,
              n, steps, tangent.c_str());
  std::printf("%6s %14s %14s %10s\n", "round", "coupled [cpu s]", "standalone", "overhead");
  double sum_coupled = 0, sum_standalone = 0;
  for (unsigned int r = 0; r < rounds; ++r)
  {
    double t0 = cpu_seconds();
    material.evaluate({double(r + 1), 1.0}, batch);
    for (auto &point : coupled)
      point->commit({double(r + 1), 1.0});
    const double c = cpu_seconds() - t0;
    t0 = cpu_seconds();
    for (auto &point : standalone)
    {
      point.apply(dG, p.load);
      point.commit();
    }
    const double s = cpu_seconds() - t0;
    std::printf("%6u %14.4f %14.4f %+9.2f%%\n", r, c, s, 100 * (c / s - 1));
    sum_coupled += c, sum_standalone += s;
  }
  std::printf("all rounds: %.4f s per RVE update coupled, %.4f s standalone (%.3g particle-steps/s): "
              "overhead %+.2f %%\n",
              sum_coupled / (rounds * points), sum_standalone / (rounds * points),
              double(n) * steps * rounds * points / sum_standalone,
              100 * (sum_coupled / sum_standalone - 1));
  return 0;
}
