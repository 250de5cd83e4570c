// bench-A (../shared/spec/bench-A.md): throughput of the DEM engine on a dense packing of 1728
// spheres between six walls. Prepares the dense state once (cached as HDF5), then times windows
// of steps from it for several effect sets. A benchmark, not a test: it prints figures.
//
//   bench_a [--steps N] [--repeats R] [--state FILE] [--skin S]
//           [--variants full,normal,rt,rt0,linear,energy,periodic,species] [--kernels
//           auto|baseline] [--pair-loop lanes|one]
// Variants: full = Luding + viscosity + sliding friction (the bench-A law); normal = without
// friction; rt0 = rolling/torsion springs given but mu_r = mu_o = 0; rt = mu_r = mu_o = 0.1;
// linear = the peers' linear spring-dashpot + sliding; energy = full with the energy ledger;
// periodic = full in a periodic cell of the dense box instead of its walls; species = full with
// the particles alternating between two materials whose pair laws are the same but given per
// pair (an inactive rolling spring tells them apart): the cost of the species lookup alone.
// S: neighbour skin in units of the smallest radius (default 0.1). --kernels baseline: the force
// loops in their baseline (SSE2) encoding, not AVX2 where the CPU has it (dem/kernel_isa.h).
// --pair-loop one: the pair loop one pair at a time, not four (dem/pair_lanes.h).
#include "dem/generate.h"
#include "dem/io/state_file.h"
#include "dem/kernel_isa.h"
#include "dem/observables.h"
#include "dem/system.h"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace fe2dem::dem;

namespace
{
  constexpr double kDt = 5e-10;
  constexpr double kDenseSide = 1.15e-4;

  /// The bench-A law; `variant` selects the effect set timed.
  ContactParameters law(const std::string &variant)
  {
    ContactParameters p;
    p.k1 = 250;
    p.k2_max = 500;
    p.kc = 100;
    p.phi_f = 0.05;
    p.gamma = 5e-7;
    p.sliding = {100, 1e-7, 1.0};
    p.rolling = {50, 0, 0};
    p.torsion = {50, 0, 0};
    if (variant == "normal")
      p.sliding.mu = 0;
    if (variant == "rt")
      p.rolling.mu = p.torsion.mu = 0.1;
    if (variant == "linear") // the peers' law: linear spring-dashpot + sliding friction
    {
      p.k1 = p.k2_max;
      p.kc = 0;
      p.phi_f = 0;
    }
    return p; // "full" and "rt0" (rolling/torsion springs present, mu = 0)
  }

  Box loose_box()
  {
    Box box;
    box.upper = Vec3::Constant(1.45e-4);
    return box;
  }

  Particles loose_particles(Box &box)
  {
    PackingSpec spec;
    spec.count = 1728;
    spec.radii = {5e-6, 5e-7, 2};
    spec.density = 2000;
    spec.seed = 2024;
    spec.solid_fraction = 0.30;
    spec.initial_speed = 1e-3;
    return generate_random_packing(spec, box);
  }

  /// Loose packing compressed isotropically by the six walls (cosine programme) to the dense
  /// side, then held with background damping until nearly static.
  SystemState prepare(const std::string &path)
  {
    Box box = loose_box();
    Particles P = loose_particles(box);
    const ContactParameters p = law("full");
    std::vector<Wall> w = box_walls(p, box);
    const double travel = 0.5 * ((box.upper - box.lower)[0] - kDenseSide);
    const double compression_time = 5e-5;
    for (Wall &wall : w)
    {
      wall.programme.control = WallControl::cosine;
      wall.programme.amplitude = travel;
      wall.programme.period = 2 * compression_time;
    }
    SimulationSettings s;
    s.time_step = kDt;
    s.background_damping = 5e-7;
    s.background_spin_damping = 2e-6;
    System system(std::move(P), box, w, p, s);
    std::fprintf(stderr, "bench-A: preparing the dense state (%zu particles)...\n",
                 system.particles().size());
    const auto steps = std::uint64_t(compression_time / kDt);
    for (std::uint64_t n = 0; n < steps; ++n)
      system.step(false);
    for (Wall &wall : system.walls())
      wall.programme.control = WallControl::fixed;
    for (std::uint64_t n = 0; n < 100000; ++n)
    {
      const bool check = n % 5000 == 4999;
      system.step(check);
      if (check)
      {
        const Observables o = observe(system);
        std::fprintf(stderr, "  hold %6llu: kinetic/stored %.2e, C %.2f, wall contacts %zu\n",
                     (unsigned long long)n + 1, (o.kinetic + o.rotational) / o.stored_normal,
                     2.0 * o.contacts / system.particles().size(), o.wall_contacts);
        if (o.kinetic + o.rotational < 1e-4 * o.stored_normal)
          break;
      }
    }
    io::save_state(path, system.state());
    return system.state();
  }

  /// Wall-clock and CPU seconds of a window: on a loaded machine the CPU time of the process
  /// is the fairer measure (the wall clock also counts the time other processes ran).
  struct Timing
  {
    double seconds, cpu_seconds, contacts, wall_contacts, pairs_listed;
  };

  double cpu_time()
  {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }

  std::size_t touching(const ContactHistory &h)
  {
    return std::size_t(std::count(h.touching.begin(), h.touching.end(), 1));
  }

  std::string periodic_state_path = "bench_a_periodic.h5";

  /// The periodic variant's state: the dense particles settled in their cell (the images across
  /// the former walls push at first), held with background damping until nearly static as the
  /// walled state was; cached beside the dense state.
  SystemState settled_periodic(System system, const std::string &path)
  {
    if (std::filesystem::exists(path))
      try
      {
        return io::load_state(path);
      }
      catch (const std::runtime_error &)
      {
      }
    std::fprintf(stderr, "bench-A: settling the periodic state...\n");
    SimulationSettings s = system.settings();
    s.background_damping = 5e-7;
    s.background_spin_damping = 2e-6;
    System damped(system.particles(), system.cell(), system.pair_contact(), s);
    for (std::uint64_t n = 0; n < 200000; ++n)
    {
      const bool check = n % 5000 == 4999;
      damped.step(check);
      if (check &&
          [&]
          {
            const Observables o = observe(damped);
            return o.kinetic + o.rotational < 1e-4 * o.stored_normal;
          }())
        break;
    }
    io::save_state(path, damped.state());
    return damped.state();
  }

  /// The dense state with the variant's law, between its fixed walls; or, for `periodic`, its
  /// particles in a periodic cell of the walls' box (the images across the faces touch as the
  /// walls did), history starting afresh.
  System dense_system(const SystemState &dense, const std::string &variant, double skin)
  {
    Box box = loose_box();
    Particles P = loose_particles(box); // same radii and order as the saved state
    const ContactParameters p =
        law(variant == "periodic" || variant == "species" ? "full" : variant);
    SimulationSettings s;
    s.time_step = kDt;
    s.skin = skin * P.min_radius();
    s.track_energy = variant == "energy";
    if (variant == "periodic")
    {
      // box_walls order: x-, x+, y-, y+, z-, z+
      const Vec3 lower(dense.wall_position[0], dense.wall_position[2], dense.wall_position[4]);
      const Vec3 upper(dense.wall_position[1], dense.wall_position[3], dense.wall_position[5]);
      Particles Q = dense.particles;
      for (Vec3 &x : Q.position)
        x -= lower;
      System periodic(std::move(Q), PeriodicCell::box(upper - lower), p, s);
      periodic.restore(settled_periodic(periodic, periodic_state_path));
      return periodic;
    }
    if (variant == "species")
    {
      ContactParameters listed = p;
      listed.rolling.k = 1; // mu = 0: the same forces, another table entry
      ContactTable table(2, p);
      table.set(0, 1, listed);
      for (std::size_t i = 0; i < P.size(); ++i)
        P.material[i] = std::uint8_t(i % 2);
      System system(std::move(P), box, box_walls(p, box), table, s);
      system.restore(dense, /*adapt_effects=*/true);
      for (std::size_t i = 0; i < system.particles().size(); ++i)
        system.particles().material[i] = std::uint8_t(i % 2);
      for (Wall &w : system.walls())
        w.programme.control = WallControl::fixed;
      return system;
    }
    System system(std::move(P), box, box_walls(p, box), p, s);
    system.restore(dense, /*adapt_effects=*/true);
    for (Wall &w : system.walls())
      w.programme.control = WallControl::fixed;
    return system;
  }

  Timing time_window(const SystemState &dense, const std::string &variant, std::uint64_t steps,
                     double skin)
  {
    System system = dense_system(dense, variant, skin);
    double contacts = 0, wall_contacts = 0;
    auto sample = [&]()
    {
      contacts += double(touching(system.neighbours().pairs.history));
      for (const WallList &l : system.neighbours().walls)
        wall_contacts += double(touching(l.history));
    };
    sample();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_time();
    for (std::uint64_t n = 0; n < steps; ++n)
      system.step(false);
    const double cpu_seconds = cpu_time() - cpu_start;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    sample();
    return {seconds, cpu_seconds, contacts / 2, wall_contacts / 2,
            double(system.neighbours().pairs.size())};
  }
} // namespace

int main(int argc, char **argv)
{
  std::uint64_t steps = 20000;
  int repeats = 3;
  std::string state_path = "bench_a_dense.h5";
  std::string variants = "full,normal,rt0,rt,linear,energy,periodic,species";
  double skin = 0.1;
  for (int a = 1; a + 1 < argc; a += 2)
  {
    const std::string arg = argv[a];
    if (arg == "--steps")
      steps = std::stoull(argv[a + 1]);
    else if (arg == "--repeats")
      repeats = std::stoi(argv[a + 1]);
    else if (arg == "--state")
    {
      state_path = argv[a + 1];
      periodic_state_path =
          (std::filesystem::path(state_path).parent_path() / "bench_a_periodic.h5").string();
    }
    else if (arg == "--variants")
      variants = argv[a + 1];
    else if (arg == "--skin")
      skin = std::stod(argv[a + 1]);
    else if (arg == "--kernels" &&
             (std::strcmp(argv[a + 1], "auto") == 0 || std::strcmp(argv[a + 1], "baseline") == 0))
      use_baseline_kernels(std::strcmp(argv[a + 1], "baseline") == 0);
    else if (arg == "--pair-loop" &&
             (std::strcmp(argv[a + 1], "lanes") == 0 || std::strcmp(argv[a + 1], "one") == 0))
      use_one_pair_loop(std::strcmp(argv[a + 1], "one") == 0);
    else
    {
      std::fprintf(stderr, "unknown option %s\n", argv[a]);
      return 2;
    }
  }
  // The cached dense state is reused unless it is missing or unreadable (e.g. an older format).
  SystemState dense;
  try
  {
    dense = std::filesystem::exists(state_path) ? io::load_state(state_path) : prepare(state_path);
  }
  catch (const std::runtime_error &e)
  {
    std::fprintf(stderr, "bench-A: %s; preparing it again\n", e.what());
    dense = prepare(state_path);
  }

  std::vector<std::string> names;
  std::stringstream list(variants);
  for (std::string v; std::getline(list, v, ',');)
    names.push_back(v);
  // Interleave the variants so that machine noise hits them alike; report medians.
  std::map<std::string, std::vector<Timing>> timings;
  for (int r = 0; r < repeats; ++r)
    for (const std::string &v : names)
      timings[v].push_back(time_window(dense, v, steps, skin));

  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf(
      "bench-A: %zu particles, %llu steps per window, %d repeats (median), skin %.2f a_min, "
      "%s kernels, pair loop %s, peak RSS %.0f MB\n",
      dense.particles.size(), (unsigned long long)steps, repeats, skin,
      avx2_kernels() ? "AVX2" : "baseline",
      pair_lanes() ? "four pairs at a time" : "one pair at a time", usage.ru_maxrss / 1024.0);
  std::printf("%-8s %10s %14s %12s %10s %10s %12s %12s\n", "variant", "steps/s", "particle-st/s",
              "ns/contact", "contacts", "wall-c", "listed pairs", "cpu steps/s");
  for (const std::string &v : names)
  {
    auto t = timings[v];
    std::sort(t.begin(), t.end(),
              [](const Timing &a, const Timing &b) { return a.seconds < b.seconds; });
    const Timing &m = t[t.size() / 2];
    const double rate = double(steps) / m.seconds;
    std::sort(t.begin(), t.end(),
              [](const Timing &a, const Timing &b) { return a.cpu_seconds < b.cpu_seconds; });
    const double cpu_rate = double(steps) / t[t.size() / 2].cpu_seconds;
    std::printf("%-8s %10.0f %14.3e %12.1f %10.0f %10.0f %12.0f %12.0f\n", v.c_str(), rate,
                rate * double(dense.particles.size()), 1e9 / rate / (m.contacts + m.wall_contacts),
                m.contacts, m.wall_contacts, m.pairs_listed, cpu_rate);
  }
  return 0;
}
