// Memory of the RVEs an FE^2 run holds (docs/performance.md, "Memory per RVE"): K material points
// of one prepared sample, loaded and taken through one strain increment (apply + commit, as a
// quadrature point holds them), measured from the allocator (glibc's mallinfo2: bytes in use, heap and mapped blocks),
// against bare SystemStates of the same sample, so that the copies a point keeps show.
// A benchmark-style report, not a test.
//   rve_memory SAMPLE.h5... [--points K] [--steps S] [--increments M]
// (M increments of S steps each, apply + commit, as FE2 calls them: under callgrind, two values
// of M give the instructions per step with each burst's set-up included; docs/performance.md)
// SAMPLE.h5: prepared periodic samples, e.g. output/fe2/samples/*.h5 of examples/fe2/run.sh.
#include "dem/io/state_file.h"
#include "dem/rve/material_point.h"

#include <malloc.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace fe2dem::dem;

namespace
{
  /// Bytes in use: the heap's and the large blocks malloc maps on their own (vectors of big
  /// RVEs are such blocks).
  double in_use()
  {
    const struct mallinfo2 m = mallinfo2();
    return double(m.uordblks + m.hblkhd);
  }
} // namespace

int main(int argc, char **argv)
{
  std::vector<std::string> files;
  unsigned int points = 20, steps = 200, increments = 1;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if ((arg == "--points" || arg == "--steps" || arg == "--increments") && a + 1 < argc)
      (arg == "--points" ? points : arg == "--steps" ? steps : increments) = std::stoul(argv[++a]);
    else
      files.push_back(arg);
  }
  if (files.empty() || points == 0)
  {
    std::fprintf(stderr,
                 "usage: rve_memory SAMPLE.h5... [--points K] [--steps S] [--increments M]\n");
    return 2;
  }
  std::printf("particles  pairs/particle  state B/particle  point B/particle (loaded, after an "
              "increment)  copies of the state  kB per RVE\n");
  for (const std::string &file : files)
  {
    double start = in_use();
    std::vector<SystemState> states;
    for (unsigned int k = 0; k < points; ++k)
      states.push_back(io::load_state(file));
    const double state_bytes = (in_use() - start) / points;
    const SystemState &state = states.front();
    const double n = double(state.particles.size());

    std::vector<rve::MaterialPoint> rves;
    rves.reserve(points);
    start = in_use();
    for (unsigned int k = 0; k < points; ++k)
      rves.push_back(rve::MaterialPoint::load(file));
    const double loaded = (in_use() - start) / points;
    rve::LoadSettings load;
    load.steps = steps;
    Mat3 dG = Mat3::Zero();
    dG(2, 2) = -1e-4;
    for (rve::MaterialPoint &p : rves)
      for (unsigned int k = 0; k < increments; ++k)
      {
        p.apply(dG, load);
        p.commit();
      }
    const double used = (in_use() - start) / points;
    std::printf("%9.0f  %14.2f  %16.0f  %16.0f  %16.0f  %19.2f  %10.1f\n", n,
                double(state.neighbours.pairs.size()) / n, state_bytes / n, loaded / n, used / n,
                used / state_bytes, used / 1024);
  }
  return 0;
}
