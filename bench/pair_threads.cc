// Threads over the pair loop of one large system (dem/pair_threads.h): steps per second of a
// periodic sample of N spheres (a jittered, overlapping simple cubic lattice with the bench-A
// law, sheared; with --servo 1 the z axis is stress-controlled, so that every step is measured)
// on 1 and on T threads, in interleaved windows, and a check that both end bit for bit in the
// same state.
// A benchmark, not a test: it prints figures.
//
//   pair_threads [--side n] [--steps S] [--repeats R] [--threads T] [--servo 0|1]  (N = n^3)
#include "clock.h"
#include "dem/generate.h"
#include "dem/system.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace fe2dem::dem;

namespace
{
  constexpr double kRadius = 5e-6, kDensity = 2000;

  System sample(int n, int threads, bool servo)
  {
    const double s0 = 1.98 * kRadius;
    Random random(2);
    Particles P;
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n; ++z)
        {
          const Vec3 j(random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5);
          P.add(s0 * (Vec3(x, y, z) + Vec3::Constant(0.5) + 0.1 * j), kRadius, kDensity);
        }
    PeriodicCell cell = PeriodicCell::box(Vec3::Constant(n * s0));
    cell.control.velocity_gradient(0, 1) = 1e3;
    cell.control.stress_controlled(2, 2) = servo;
    cell.control.target_stress(2, 2) = servo ? 1e6 : 0;
    ContactParameters law; // bench-A's
    law.k1 = 250;
    law.k2_max = 500;
    law.kc = 100;
    law.phi_f = 0.05;
    law.gamma = 5e-7;
    law.sliding = {100, 1e-7, 1.0};
    SimulationSettings s;
    s.time_step = 5e-10;
    s.skin = 0.1 * kRadius;
    s.threads = threads;
    return System(std::move(P), cell, law, s);
  }

} // namespace

int main(int argc, char **argv)
{
  int side = 20, repeats = 3, threads = 2, servo = 0;
  long steps = 2000;
  for (int a = 1; a + 1 < argc; a += 2)
  {
    const std::string arg = argv[a];
    if (arg == "--side")
      side = std::atoi(argv[a + 1]);
    else if (arg == "--steps")
      steps = std::atol(argv[a + 1]);
    else if (arg == "--repeats")
      repeats = std::atoi(argv[a + 1]);
    else if (arg == "--threads")
      threads = std::atoi(argv[a + 1]);
    else if (arg == "--servo")
      servo = std::atoi(argv[a + 1]);
    else
    {
      std::fprintf(stderr, "usage: pair_threads [--side n] [--steps S] [--repeats R] "
                           "[--threads T] [--servo 0|1]\n");
      return 2;
    }
  }
  System one = sample(side, 1, servo), many = sample(side, threads, servo);
  std::vector<double> t1, tn;
  for (int r = 0; r < repeats; ++r) // interleaved: machine noise hits both alike
    for (System *s : {&one, &many})
    {
      const double start = fe2dem::bench::seconds();
      for (long k = 0; k < steps; ++k)
        s->step(false);
      (s == &one ? t1 : tn).push_back(fe2dem::bench::seconds() - start);
    }
  bool same = one.cell().H == many.cell().H;
  for (std::size_t p = 0; p < one.particles().size(); ++p)
    same = same && one.particles().position[p] == many.particles().position[p];
  std::sort(t1.begin(), t1.end());
  std::sort(tn.begin(), tn.end());
  const double m1 = t1[t1.size() / 2], mn = tn[tn.size() / 2];
  std::printf("pair_threads: %zu spheres, %zu listed pairs, %ld steps per window, %d repeats "
              "(median)\n",
              one.particles().size(), one.neighbours().pairs.size(), steps, repeats);
  std::printf("1 thread: %.0f steps/s; %d threads: %.0f steps/s; speed-up %.3f, efficiency "
              "%.1f %%; final states %s\n",
              steps / m1, threads, steps / mn, m1 / mn, 100 * m1 / mn / threads,
              same ? "bit-identical" : "DIFFER");
  return same ? 0 : 1;
}
