// Cost of a particle snapshot (dem/io/vtu_writer.h): file size and write time of one VTU for
// loose packings of N spheres (docs/performance.md). A benchmark, not a test: it prints figures.
//
//   vtu_write [--counts 1728,8000] [--repeats K] [--dir DIR]
// Each count's snapshot is written K times to DIR/vtu_write_<N>.vtu (default: the system's
// temporary directory), the counts interleaved so that machine noise hits them alike.
#include "dem/generate.h"
#include "dem/io/vtu_writer.h"

#include <time.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace fe2dem::dem;

namespace
{
  /// bench-A's loose packing of `count` spheres; spins, forces and contact counts get random
  /// values so that every field is as long to write as in a running scene (not a string of 0).
  Particles packing(std::size_t count, std::vector<std::uint32_t> &contacts)
  {
    PackingSpec spec;
    spec.count = count;
    spec.radii = {5e-6, 5e-7, 2};
    spec.density = 2000;
    spec.seed = 2024;
    spec.solid_fraction = 0.30;
    spec.initial_speed = 1e-3;
    Box box;
    box.upper = Vec3::Constant(1e-3);
    Particles P = generate_random_packing(spec, box);
    Random random(7);
    auto uniform = [&](double s) { return s * (2 * random.uniform() - 1); };
    contacts.resize(count);
    for (std::size_t i = 0; i < count; ++i)
    {
      P.spin[i] = Vec3(uniform(1e3), uniform(1e3), uniform(1e3));
      P.force[i] = Vec3(uniform(1e-4), uniform(1e-4), uniform(1e-4));
      contacts[i] = std::uint32_t(random.next() % 13);
    }
    return P;
  }

  double cpu_time()
  {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }

  struct Case
  {
    Particles particles;
    std::vector<std::uint32_t> contacts;
    std::string path;
    double seconds = 0, cpu_seconds = 0;
  };
} // namespace

int main(int argc, char **argv)
{
  std::string counts = "1728,8000";
  int repeats = 20;
  std::string dir = std::filesystem::temp_directory_path().string();
  for (int a = 1; a + 1 < argc; a += 2)
  {
    const std::string arg = argv[a];
    if (arg == "--counts")
      counts = argv[a + 1];
    else if (arg == "--repeats")
      repeats = std::stoi(argv[a + 1]);
    else if (arg == "--dir")
      dir = argv[a + 1];
    else
    {
      std::fprintf(stderr, "unknown option %s\n", argv[a]);
      return 2;
    }
  }
  std::vector<Case> cases;
  std::stringstream list(counts);
  for (std::string n; std::getline(list, n, ',');)
  {
    Case c;
    c.particles = packing(std::stoul(n), c.contacts);
    c.path = dir + "/vtu_write_" + n + ".vtu";
    cases.push_back(std::move(c));
  }
  for (int r = 0; r < repeats; ++r)
    for (Case &c : cases)
    {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = cpu_time();
      io::write_particles_vtu(c.path, c.particles, c.contacts);
      c.cpu_seconds += cpu_time() - cpu_start;
      c.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

  std::printf("vtu_write: %d snapshots per count (mean), written to %s\n", repeats, dir.c_str());
  std::printf("%10s %12s %16s %14s %18s\n", "particles", "bytes", "bytes/particle", "ms/snapshot",
              "cpu ms/snapshot");
  for (const Case &c : cases)
  {
    const auto bytes = std::filesystem::file_size(c.path);
    const double n = double(c.particles.size());
    std::printf("%10zu %12llu %16.1f %14.3f %18.3f\n", c.particles.size(),
                (unsigned long long)bytes, double(bytes) / n, 1e3 * c.seconds / repeats,
                1e3 * c.cpu_seconds / repeats);
    std::filesystem::remove(c.path);
  }
  return 0;
}
