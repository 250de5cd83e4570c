// Wall time of small periodic RVEs as FE2 steps them (docs/performance.md, "Small periodic
// RVEs: wall time"): for each prepared sample, a material point taking bursts of S DEM steps
// (apply + commit, as a quadrature point's increments), timed in windows interleaved across
// the samples (machine noise hits them alike), reported as particle-steps per second and as
// nanoseconds per touching contact and step. A benchmark, not a test.
//   rve_speed SAMPLE.h5... [--steps S] [--particle-steps P] [--repeats R] [--pair-loop one|lanes]
// P: particle-steps per window and sample (default 2e6: bursts = P / (N S)). --pair-loop one:
// the pair loop one pair at a time, not four (dem/pair_lanes.h).
#include "clock.h"
#include "dem/kernel_isa.h"
#include "dem/rve/material_point.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace fe2dem::dem;

int main(int argc, char **argv)
{
  std::vector<std::string> files;
  unsigned long steps = 200, repeats = 5;
  double particle_steps = 2e6;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--steps" && a + 1 < argc)
      steps = std::stoul(argv[++a]);
    else if (arg == "--repeats" && a + 1 < argc)
      repeats = std::stoul(argv[++a]);
    else if (arg == "--particle-steps" && a + 1 < argc)
      particle_steps = std::stod(argv[++a]);
    else if (arg == "--pair-loop" && a + 1 < argc &&
             (std::string(argv[a + 1]) == "one" || std::string(argv[a + 1]) == "lanes"))
      use_one_pair_loop(std::string(argv[++a]) == "one");
    else if (arg.rfind("--", 0) == 0)
    {
      std::fprintf(stderr, "usage: rve_speed SAMPLE.h5... [--steps S] [--particle-steps P] "
                           "[--repeats R] [--pair-loop one|lanes]\n");
      return 2;
    }
    else
      files.push_back(arg);
  }
  if (files.empty() || steps == 0 || repeats == 0)
  {
    std::fprintf(stderr, "rve_speed: give at least one sample, and S, R > 0\n");
    return 2;
  }
  std::vector<rve::MaterialPoint> points;
  std::vector<unsigned long> bursts;
  std::vector<std::vector<double>> seconds(files.size());
  for (const std::string &f : files)
  {
    points.push_back(rve::MaterialPoint::load(f));
    const double n = double(points.back().system().particles().size());
    bursts.push_back(std::max(1ul, (unsigned long)(particle_steps / (n * double(steps)))));
  }
  rve::LoadSettings load;
  load.steps = steps;
  Mat3 dG = Mat3::Zero();
  dG(2, 2) = -1e-6; // a small compressive increment per burst, as a loading macro step
  for (unsigned long r = 0; r < repeats; ++r)
    for (std::size_t k = 0; k < points.size(); ++k)
    {
      const double start = fe2dem::bench::seconds();
      for (unsigned long b = 0; b < bursts[k]; ++b)
      {
        points[k].apply(dG, load);
        points[k].commit();
      }
      seconds[k].push_back(fe2dem::bench::seconds() - start);
    }
  std::printf("particles  contacts  bursts x steps  particle-steps/s  ns per contact-step\n");
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    std::sort(seconds[k].begin(), seconds[k].end());
    const double t = seconds[k][seconds[k].size() / 2] / double(bursts[k] * steps);
    const double n = double(points[k].system().particles().size());
    const double contacts = points[k].internal_variables().contacts;
    std::printf("%9.0f  %8.0f  %6lu x %-6lu  %16.3e  %19.1f\n", n, contacts, bursts[k], steps,
                n / t, 1e9 * t / contacts);
  }
  return 0;
}
