// Accuracy against cost of the periodic RVE material point (docs/accuracy-cost.md, "RVE material
// point"): the paper's material (protocols/paper_material.h, kc = k^_2/5) prepared in a periodic
// cell, loaded in uniaxial stress (lateral stresses held at p_r by the cell servo).
//   tangent.csv     tangent (a) contact network vs (b) perturbation (three sizes) along a
//                   tension path to and past the peak: uniaxial moduli 1/S_11, the curve's own
//                   slope, |C_a - C_b| / |C_b| (smallest size) and the time of each
//   increments.csv  one strain (compression to 0.004) applied with increments of several sizes
//                   and steps per increment: stress error against the finest, wall time
//   size.csv        C1 and the stress at a compression of 0.004 for several particle counts and
//                   seeds: scatter and cost
//   roughness.csv   how smooth the stress is as a function of the imposed strain increment:
//                   from states along a compression and a tension path through their peaks,
//                   one plane-strain increment and the same scaled by 1 + eta; the change
//                   against eta falls with eta where the response is smooth and stays at a floor where the
//                   packing's rearrangements make it rough (the floor a Newton residual on
//                   these RVEs cannot go below); and the error of its linearisation (the
//                   derivative from eta = 1e-6), which grows as eta^2 where the response is
//                   smooth and as eta once contact events lie between the two increments
// A benchmark-style report, not a test. Usage: rve_accuracy OUTDIR [--quick] [--only PART]
// (PART: size, tangent, increments or roughness; the samples are cached in OUTDIR)
#include "dem/generate.h"
#include "dem/io/state_file.h"
#include "dem/protocols/paper_material.h"
#include "dem/rve/material_point.h"
#include "dem/rve/preparation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace fe2dem::dem;
using namespace fe2dem::dem::rve;

namespace
{
  namespace paper = protocols::paper;
  using paper::kSigma0;

  double seconds_since(std::chrono::steady_clock::time_point t0)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  /// A relaxed periodic sample of n spheres (cached as OUTDIR/sample_n_seed_mu0.h5: the name
  /// carries the unloading's friction, so that a sample relaxed with friction by an older build
  /// of this bench is never reused) and its scene.
  struct Sample
  {
    RveScene scene;
    SystemState relaxed;
    double preparation_seconds = 0;
  };

  Sample prepared(std::size_t n, std::uint64_t seed, const std::string &dir)
  {
    PeriodicCell cell;
    Particles P = generate_periodic_packing(paper::loose_packing(n, seed), cell);
    const ContactParameters law = paper::pair_law();
    const SimulationSettings s = paper::settings(P, law, 0.02);
    System system(std::move(P), cell, law, s);
    Sample out;
    const std::string file =
        dir + "/sample_" + std::to_string(n) + "_" + std::to_string(seed) + "_mu0.h5";
    const auto t0 = std::chrono::steady_clock::now();
    if (std::filesystem::exists(file))
      out.relaxed = io::load_state(file);
    else
    {
      PreparationSettings p;
      p.sintering_pressure = 1e-2 * kSigma0;
      p.relaxed_pressure = paper::kRelaxedPressure;
      p.relaxed_kc = paper::kWeakKc;
      p.ramp_time = 2e-7;
      // unloading frictionless, as the study's preparation (docs/validation.md): the paper's
      // relaxed packing and C1 (the law's mu = 1 is restored for the relaxed sample)
      p.relaxed_sliding_friction = 0;
      p.until.max_steps = 400000;
      const PreparationOutcome o = prepare_periodic_sample(system, p);
      out.relaxed = o.relaxed;
      io::save_state(file, out.relaxed);
    }
    out.preparation_seconds = seconds_since(t0);
    system.set_pair_adhesion(paper::kWeakKc);
    out.scene = RveScene::of(system);
    return out;
  }

  /// Uniaxial stress along x, the lateral stresses held at p_r (compression).
  LoadSettings uniaxial(std::uint64_t steps)
  {
    return LoadSettings::uniaxial_stress(0, -paper::kRelaxedPressure, steps);
  }

  Mat3 axial(double e)
  {
    Mat3 g = Mat3::Zero();
    g(0, 0) = e;
    return g;
  }

  /// Uniaxial-stress modulus of a 6x6 stiffness: 1 / (C^-1)_11.
  double axial_modulus(const Matrix6 &C)
  {
    return 1.0 / C.inverse()(0, 0);
  }

  /// Axial stress (tension positive) after loading to `strain` in increments de with `steps`
  /// steps each; the curve's first increment gives C1.
  struct PathResult
  {
    double c1 = 0, stress = 0, seconds = 0;
  };
  PathResult load_path(const Sample &s, double strain, double de, std::uint64_t steps)
  {
    MaterialPoint point(s.scene, s.relaxed);
    const auto t0 = std::chrono::steady_clock::now();
    PathResult r;
    const int n = int(std::lround(std::abs(strain) / de));
    for (int k = 0; k < n; ++k)
    {
      const Mat3 sigma = point.apply(axial(strain / n), uniaxial(steps));
      point.commit();
      if (k == 0)
        r.c1 = sigma(0, 0) / (strain / n);
      r.stress = sigma(0, 0);
    }
    r.seconds = seconds_since(t0);
    return r;
  }

  void tangents(const Sample &s, const std::string &dir, bool quick)
  {
    // (b) with three perturbation sizes, each run at least at the path's strain rate
    const std::vector<double> perturbations = {1e-5, 1e-4, 1e-3};
    const double de = 2.5e-4; // tension (tension positive)
    const std::uint64_t steps = 500;
    std::ofstream out(dir + "/tangent.csv");
    out << "strain,stress_over_sigma0,lateral_yy_over_sigma0,lateral_zz_over_sigma0,"
           "E_curve_over_sigma0,E_a_over_sigma0";
    for (double e : perturbations)
      out << ",E_b_" << e << "_over_sigma0";
    out << ",relative_difference,seconds_a,seconds_b\n";
    MaterialPoint point(s.scene, s.relaxed);
    const int increments = quick ? 16 : 240, every = quick ? 4 : 8; // to 0.06: past the peak
    double previous = 0;
    for (int k = 1; k <= increments; ++k)
    {
      const Mat3 stress = point.apply(axial(de), uniaxial(steps));
      const double sigma = stress(0, 0);
      point.commit();
      const double slope = (sigma - previous) / de;
      previous = sigma;
      if (k % every != 0)
        continue;
      auto t0 = std::chrono::steady_clock::now();
      const Matrix6 Ca = point.tangent(TangentMethod::contact_network);
      const double ta = seconds_since(t0);
      out << k * de << ',' << sigma / kSigma0 << ',' << stress(1, 1) / kSigma0 << ','
          << stress(2, 2) / kSigma0 << ',' << slope / kSigma0 << ',' << axial_modulus(Ca) / kSigma0;
      std::printf("tangent at %.4f (sigma %.3e, lateral %.1e %.1e): curve %.4f, E_a %.4f, E_b",
                  k * de, sigma / kSigma0, stress(1, 1) / kSigma0, stress(2, 2) / kSigma0,
                  slope / kSigma0, axial_modulus(Ca) / kSigma0);
      Matrix6 Cb = Matrix6::Zero();
      double tb = 0;
      for (double e : perturbations)
      {
        TangentSettings ts;
        ts.strain = e;
        ts.steps = std::max<std::uint64_t>(200, std::uint64_t(e / std::abs(de) * steps));
        t0 = std::chrono::steady_clock::now();
        const Matrix6 C = point.tangent(TangentMethod::perturbation, ts);
        if (e == perturbations.front())
        {
          Cb = C;
          tb = seconds_since(t0);
        }
        out << ',' << axial_modulus(C) / kSigma0;
        std::printf(" %.4f", axial_modulus(C) / kSigma0);
      }
      out << ',' << (Ca - Cb).norm() / Cb.norm() << ',' << ta << ',' << tb << '\n';
      std::printf(" (sigma0); %.2g s / %.2g s\n", ta, tb);
    }
  }

  void increments(const Sample &s, const std::string &dir, bool quick)
  {
    std::ofstream out(dir + "/increments.csv");
    out << "increment,steps_per_increment,strain_rate,stress_over_sigma0,relative_error,seconds\n";
    const double strain = -0.004, dt = s.scene.settings.time_step;
    const std::vector<double> sizes =
        quick ? std::vector<double>{1e-3, 4e-3} : std::vector<double>{2.5e-4, 1e-3, 4e-3};
    const std::vector<std::uint64_t> steps =
        quick ? std::vector<std::uint64_t>{250, 1000}
              : std::vector<std::uint64_t>{125, 500, 2000, 8000};
    // the finest: the smallest increments, the most steps each (the slowest loading)
    const PathResult reference = load_path(s, strain, sizes.front(), steps.back());
    for (double de : sizes)
      for (std::uint64_t n : steps)
      {
        const PathResult r =
            (de == sizes.front() && n == steps.back()) ? reference : load_path(s, strain, de, n);
        out << de << ',' << n << ',' << de / (n * dt) << ',' << r.stress / kSigma0 << ','
            << std::abs(r.stress - reference.stress) / std::abs(reference.stress) << ','
            << r.seconds << '\n';
        std::printf("increment %.1e x %llu steps: sigma %.4e sigma0, error %.2e, %.2f s\n", de,
                    (unsigned long long)n, r.stress / kSigma0,
                    std::abs(r.stress - reference.stress) / std::abs(reference.stress), r.seconds);
      }
  }

  void sizes(const std::string &dir, bool quick)
  {
    std::ofstream out(dir + "/size.csv");
    out << "particles,seed,C1_over_sigma0,stress_over_sigma0,preparation_seconds,path_seconds\n";
    const std::vector<std::size_t> counts =
        quick ? std::vector<std::size_t>{216} : std::vector<std::size_t>{125, 216, 512};
    const int seeds = quick ? 2 : 3;
    for (std::size_t n : counts)
      for (int seed = 1; seed <= seeds; ++seed)
      {
        const Sample s = prepared(n, seed, dir);
        const PathResult r = load_path(s, -0.004, 1e-3, 500);
        out << n << ',' << seed << ',' << r.c1 / kSigma0 << ',' << r.stress / kSigma0 << ','
            << s.preparation_seconds << ',' << r.seconds << '\n';
        std::printf("N %zu seed %d: C1 %.4f sigma0, sigma(0.004) %.4e sigma0, prep %.1f s, path "
                    "%.2f s\n",
                    n, seed, r.c1 / kSigma0, r.stress / kSigma0, s.preparation_seconds, r.seconds);
      }
  }
  /// Fully strain-controlled, as an FE^2 iterate drives its RVE.
  LoadSettings strain_controlled(std::uint64_t steps)
  {
    LoadSettings l;
    l.steps = steps;
    return l;
  }

  /// One path of the roughness study: uniaxial stress with this axial strain per increment
  /// (tension positive), probed every so many increments; healed (adhesion k^_2) after
  /// heal_after increments (0: never).
  struct RoughPath
  {
    const char *name;
    double de;
    int increments, every, heal_after;
  };

  void roughness(const std::string &dir, bool quick)
  {
    std::ofstream out(dir + "/roughness.csv");
    out << "path,particles,strain,stress_over_sigma0,eta,relative_stress_change,"
           "linearisation_error\n";
    const std::vector<std::size_t> counts =
        quick ? std::vector<std::size_t>{216} : std::vector<std::size_t>{216, 512};
    // up to 0.3 of the increment: the distances between a Newton step's iterates
    const std::vector<double> etas = {1e-12, 1e-9, 1e-6, 1e-4, 1e-2, 3e-2, 1e-1, 3e-1};
    const std::uint64_t steps = 500;
    // compression: the biaxial example's axial strain per step, to 0.06 (3 x the peak's strain);
    // tension: the tangent study's, to 0.03 (the softening tail, where bonds break); and the
    // same healed at 0.009, as the component study's calibration heals it
    const std::vector<RoughPath> paths = {
        {"compression", -1e-3, quick ? 30 : 60, quick ? 10 : 5, 0},
        {"tension", 2.5e-4, quick ? 60 : 120, quick ? 20 : 10, 0},
        {"tension_healed", 2.5e-4, quick ? 60 : 120, quick ? 20 : 10, 36}};
    for (const RoughPath &path : paths)
    {
      Mat3 probe = Mat3::Zero(); // plane strain, the lateral strain a block's Poisson effect gives
      probe(0, 0) = path.de;
      probe(1, 1) = -0.4 * path.de;
      for (std::size_t n : counts)
      {
        const Sample s = prepared(n, 1, dir);
        MaterialPoint point(s.scene, s.relaxed);
        for (int k = 1; k <= path.increments; ++k)
        {
          const double sigma = point.apply(axial(path.de), uniaxial(steps))(0, 0);
          point.commit();
          if (k == path.heal_after)
          {
            point.set_adhesion(paper::kStiffness);
            point.commit();
          }
          if (k % path.every != 0)
            continue;
          const Mat3 base = point.apply(probe, strain_controlled(steps));
          if (point.apply(probe, strain_controlled(steps)) != base)
            throw std::runtime_error("roughness: the same increment gave two stresses");
          std::vector<Mat3> perturbed;
          for (double eta : etas)
            perturbed.push_back(point.apply((1 + eta) * probe, strain_controlled(steps)));
          // the derivative along the probe, from eta = 1e-6 (etas[2]): far above round-off,
          // far below any contact event seen
          const Mat3 slope = (perturbed[2] - base) / etas[2];
          std::printf("%s, N %zu at %.4f (sigma %.3e sigma0): eta, |d sigma| / |sigma|, "
                      "linearisation error:",
                      path.name, n, k * path.de, sigma / kSigma0);
          for (std::size_t e = 0; e < etas.size(); ++e)
          {
            const double change = (perturbed[e] - base).norm() / base.norm();
            const double nonlinear = (perturbed[e] - base - etas[e] * slope).norm() / base.norm();
            out << path.name << ',' << n << ',' << k * path.de << ',' << sigma / kSigma0 << ','
                << etas[e] << ',' << change << ',' << nonlinear << '\n';
            std::printf(" %.0e: %.2e %.1e", etas[e], change, nonlinear);
          }
          std::printf("\n");
          point.rollback();
        }
      }
    }
  }
} // namespace

int main(int argc, char **argv)
{
  bool quick = false, usage_error = false;
  std::string dir, only;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--quick")
      quick = true;
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else if (dir.empty() && a[0] != '-')
      dir = a;
    else
      usage_error = true;
  }
  if (usage_error || dir.empty() || !(only.empty() || only == "size" || only == "tangent" ||
                       only == "increments" || only == "roughness"))
  {
    std::fprintf(stderr, "usage: rve_accuracy OUTDIR [--quick] [--only "
                         "size|tangent|increments|roughness]\n");
    return 2;
  }
  std::filesystem::create_directories(dir);
  auto wanted = [&](const char *part) { return only.empty() || only == part; };
  if (wanted("size"))
    sizes(dir, quick); // first: it times the preparation of every sample, cached for the rest
  if (wanted("tangent") || wanted("increments"))
  {
    const Sample s = prepared(216, 1, dir);
    if (wanted("tangent"))
      tangents(s, dir, quick);
    if (wanted("increments"))
      increments(s, dir, quick);
  }
  if (wanted("roughness"))
    roughness(dir, quick);
  return 0;
}
