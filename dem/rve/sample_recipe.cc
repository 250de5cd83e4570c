#include "sample_recipe.h"

#include "../stability.h"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace fe2dem::dem::rve
{
  std::string recipe_key(const SampleRecipe &r, std::size_t count, std::uint64_t seed)
  {
    const ContactParameters &c = r.scene.pair_contact;
    const SimulationSettings &t = r.scene.settings;
    const PreparationSettings &p = r.preparation;
    std::ostringstream text;
    text.precision(17);
    text << kPreparationVersion << ' ' << count << ' ' << seed << ' ' << r.packing.radii.mean << ' '
         << r.packing.radii.std << ' ' << r.packing.radii.truncation << ' ' << r.packing.density
         << ' ' << r.packing.solid_fraction << ' ' << c.k1 << ' ' << c.k2_max << ' ' << c.kc << ' '
         << c.phi_f << ' ' << c.gamma;
    for (const SliderParameters &m : {c.sliding, c.rolling, c.torsion})
      text << ' ' << m.k << ' ' << m.gamma << ' ' << m.mu;
    text << ' ' << t.time_step << ' ' << r.time_step_fraction << ' ' << r.skin_in_radii << ' '
         << t.track_energy << ' ' << t.background_damping << ' ' << t.background_spin_damping << ' '
         << p.precompression_rate << ' ' << p.sintering_pressure << ' ' << p.sintering_kc << ' '
         << p.relaxed_pressure << ' ' << p.relaxed_kc << ' ' << p.ramp_time << ' '
         << p.relaxed_sliding_friction << ' ' << p.until.energy_ratio << ' '
         << p.until.stress_tolerance << ' ' << p.until.check_interval << ' ' << p.until.max_steps;
    std::uint64_t h = 1469598103934665603ull;
    for (const unsigned char ch : text.str())
      h = (h ^ ch) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)h);
    return std::string(hex, 8);
  }

  void prepare_sample(const SampleRecipe &r, std::size_t count, std::uint64_t seed,
                      const std::string &file, std::ostream &log)
  {
    PackingSpec spec = r.packing;
    spec.count = count;
    spec.seed = seed;
    PeriodicCell cell;
    Particles particles = generate_periodic_packing(spec, cell);
    RveScene scene = r.scene;
    if (scene.settings.time_step == 0)
    {
      // on the stiffest adhesion the sample sees while being prepared
      ContactParameters stiffest = scene.pair_contact;
      stiffest.kc = std::max({stiffest.kc, r.preparation.sintering_kc, r.preparation.relaxed_kc});
      scene.settings.time_step =
          r.time_step_fraction * shortest_contact_time(particles, stiffest, {}).tc;
    }
    scene.settings.skin = r.skin_in_radii * particles.min_radius();
    System system(std::move(particles), cell, scene.pair_contact, scene.settings);
    if (!system.time_step_warning().empty())
      log << "preparing " << count << " spheres (seed " << seed
          << "): " << system.time_step_warning() << '\n';
    const PreparationOutcome o = prepare_periodic_sample(system, r.preparation);
    log << "prepared " << count << " spheres (seed " << seed << "): sintered in " << o.sinter.steps
        << " steps" << (o.sinter.converged ? "" : " (NOT static)") << ", relaxed in "
        << o.relax.steps << " steps" << (o.relax.converged ? "" : " (NOT static)")
        << ", solid fraction " << o.relax.last.solid_fraction << ", coordination "
        << o.relax.last.coordination << '\n';
    MaterialPoint(RveScene::of(system), o.relaxed).save(file);
  }
} // namespace fe2dem::dem::rve
