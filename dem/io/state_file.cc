#include "state_file.h"

#include "atomic_write.h"
#include "hdf5_file.h"

#include <limits>
#include <stdexcept>

namespace fe2dem::dem::io
{
  namespace
  {
    const char *const kFormat = "fe2dem DEM state";
    // 2: periodic cells, the last contact moment, local adhesion. Version 1 files (walled scenes,
    // one adhesion) are still read: what they lack has a value that continues them exactly.
    constexpr double kVersion = 2;

    std::vector<double> flatten(const std::vector<Vec3> &v)
    {
      std::vector<double> out(3 * v.size());
      for (std::size_t i = 0; i < v.size(); ++i)
        for (int d = 0; d < 3; ++d)
          out[3 * i + d] = v[i][d];
      return out;
    }

    std::vector<Vec3> unflatten(const std::vector<double> &v, std::size_t n,
                                const std::string &what, const std::string &path)
    {
      if (v.size() != 3 * n)
        throw std::runtime_error("state file '" + path + "': '" + what + "' has " +
                                 std::to_string(v.size()) + " values, expected " +
                                 std::to_string(3 * n) + " (corrupt file?)");
      std::vector<Vec3> out(n);
      for (std::size_t i = 0; i < n; ++i)
        out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      return out;
    }

    std::vector<double> checked(std::vector<double> v, std::size_t n, const std::string &what,
                                const std::string &path)
    {
      if (v.size() != n)
        throw std::runtime_error("state file '" + path + "': '" + what + "' has " +
                                 std::to_string(v.size()) + " values, expected " +
                                 std::to_string(n) + " (corrupt file?)");
      return v;
    }

    /// Row-major 3x3.
    std::vector<double> mat3(const Mat3 &m)
    {
      std::vector<double> out;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          out.push_back(m(r, c));
      return out;
    }
    Mat3 mat3(const std::vector<double> &v, const std::string &what, const std::string &path)
    {
      const auto w = checked(v, 9, what, path);
      Mat3 m;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          m(r, c) = w[3 * r + c];
      return m;
    }

    /// Images as unsigned values offset by 128 (the files store unsigned integers).
    std::vector<std::uint64_t> images(const std::vector<Image> &v)
    {
      std::vector<std::uint64_t> out;
      for (const Image &s : v)
        for (int d = 0; d < 3; ++d)
          out.push_back(std::uint64_t(int(s[d]) + 128));
      return out;
    }
    std::vector<Image> images(const std::vector<std::uint64_t> &v, std::size_t n,
                              const std::string &path)
    {
      if (v.size() != 3 * n)
        throw std::runtime_error("state file '" + path +
                                 "': 'neighbours/pair_image' does not match the pair list "
                                 "(corrupt file?)");
      std::vector<Image> out(n);
      for (std::size_t c = 0; c < n; ++c)
        for (int d = 0; d < 3; ++d)
        {
          if (v[3 * c + d] > 255)
            throw std::runtime_error("state file '" + path + "': bad pair image (corrupt file?)");
          out[c][d] = std::int8_t(int(v[3 * c + d]) - 128);
        }
      return out;
    }

    std::vector<std::uint64_t> widen(const std::vector<std::uint32_t> &v)
    {
      return {v.begin(), v.end()};
    }
    std::vector<std::uint32_t> narrow(const std::vector<std::uint64_t> &v)
    {
      return {v.begin(), v.end()};
    }

    void write_history(Hdf5File &f, const std::string &g, const ContactHistory &h)
    {
      f.create_group(g);
      f.write(g + "/touching", std::vector<std::uint64_t>(h.touching.begin(), h.touching.end()));
      f.write(g + "/effects", std::vector<std::uint64_t>{
                                  h.effects.plastic, h.effects.viscous, h.effects.sliding,
                                  h.effects.rolling, h.effects.torsion, h.effects.local_adhesion});
      f.write(g + "/kc", h.kc);
      f.write(g + "/broken", std::vector<std::uint64_t>(h.broken.begin(), h.broken.end()));
      f.write(g + "/new_kc", std::vector<double>{h.new_kc});
      f.write(g + "/delta_max", h.delta_max);
      f.write(g + "/xi_t", flatten(h.xi_t), 3);
      f.write(g + "/xi_r", flatten(h.xi_r), 3);
      f.write(g + "/xi_o", h.xi_o);
    }

    ContactHistory read_history(const Hdf5File &f, const std::string &g, std::size_t n,
                                double version)
    {
      ContactHistory h;
      const auto e = f.read_uints(g + "/effects");
      if (e.size() != (version == 1 ? 5u : 6u))
        throw std::runtime_error("state file '" + f.path() + "': bad '" + g + "/effects'");
      h.effects = {e[0] != 0, e[1] != 0, e[2] != 0, e[3] != 0, e[4] != 0, version > 1 && e[5] != 0};
      const auto touching = f.read_uints(g + "/touching");
      if (touching.size() != n)
        throw std::runtime_error("state file '" + f.path() + "': '" + g +
                                 "/touching' does not match its contact list (corrupt file?)");
      h.touching.assign(touching.begin(), touching.end());
      h.delta_max = checked(f.read_finite_doubles(g + "/delta_max"), h.effects.plastic ? n : 0,
                            g + "/delta_max", f.path());
      h.xi_t = unflatten(f.read_finite_doubles(g + "/xi_t"), h.effects.sliding ? n : 0, g + "/xi_t",
                         f.path());
      h.xi_r = unflatten(f.read_finite_doubles(g + "/xi_r"), h.effects.rolling ? n : 0, g + "/xi_r",
                         f.path());
      h.xi_o = checked(f.read_finite_doubles(g + "/xi_o"), h.effects.torsion ? n : 0, g + "/xi_o",
                       f.path());
      if (version == 1)
      {
        h.new_kc = std::numeric_limits<double>::quiet_NaN(); // unknown: the scene's (restore)
        return h;
      }
      const std::size_t n_local = h.effects.local_adhesion ? n : 0;
      h.kc = checked(f.read_finite_doubles(g + "/kc"), n_local, g + "/kc", f.path());
      const auto broken = f.read_uints(g + "/broken");
      if (broken.size() != n_local)
        throw std::runtime_error("state file '" + f.path() + "': '" + g +
                                 "/broken' does not match its contact list (corrupt file?)");
      h.broken.assign(broken.begin(), broken.end());
      h.new_kc = checked(f.read_finite_doubles(g + "/new_kc"), 1, g + "/new_kc", f.path())[0];
      return h;
    }

    const char *const kLedgerNames[] = {"wall_work",
                                        "gravity_work",
                                        "background",
                                        "viscous",
                                        "normal_work",
                                        "sliding_work",
                                        "rolling_work",
                                        "torsion_work",
                                        "initial_energy",
                                        "initial_stored_normal",
                                        "initial_stored_springs"};
    double *ledger_fields(EnergyLedger &l, int k)
    {
      double *fields[] = {&l.wall_work,
                          &l.gravity_work,
                          &l.background,
                          &l.viscous,
                          &l.normal_work,
                          &l.sliding_work,
                          &l.rolling_work,
                          &l.torsion_work,
                          &l.initial_energy,
                          &l.initial_stored_normal,
                          &l.initial_stored_springs};
      return fields[k];
    }
  } // namespace

  void write_state(Hdf5File &f, const SystemState &s)
  {
    f.write_attribute("format", kFormat);
    f.write_attribute("version", kVersion);
    f.write_attribute("time", s.time);
    f.write_attribute("step", double(s.step));
    f.write_attribute("broken_contacts", double(s.broken_contacts));
    f.write_attribute("protocol_stage", s.protocol_stage);
    EnergyLedger ledger = s.ledger;
    for (int k = 0; k < 11; ++k)
      f.write_attribute(std::string("ledger_") + kLedgerNames[k], *ledger_fields(ledger, k));

    const Particles &P = s.particles;
    f.create_group("particles");
    f.write("particles/position", flatten(P.position), 3);
    f.write("particles/velocity", flatten(P.velocity), 3);
    f.write("particles/spin", flatten(P.spin), 3);
    f.write("particles/force", flatten(P.force), 3);
    f.write("particles/torque", flatten(P.torque), 3);
    f.write("particles/radius", P.radius);
    f.write("particles/mass", P.mass);
    f.write("particles/inv_mass", P.inv_mass);
    f.write("particles/inv_inertia", P.inv_inertia);
    f.write("particles/material", std::vector<std::uint64_t>(P.material.begin(), P.material.end()));

    f.create_group("walls");
    f.write("walls/position", s.wall_position);
    f.write("walls/start_position", s.wall_start_position);
    f.write("walls/start_time", s.wall_start_time);
    f.write("walls/velocity", s.wall_velocity);
    f.write("walls/normal_force", s.wall_normal_force);

    if (s.periodic)
    {
      f.create_group("cell");
      f.write("cell/edges", mat3(s.cell), 3);
      f.write("cell/velocity_gradient", mat3(s.velocity_gradient), 3);
    }
    f.write("contact_moment", mat3(s.contact_moment), 3);

    const NeighbourList &nl = s.neighbours;
    f.create_group("neighbours");
    f.write("neighbours/skin", std::vector<double>{nl.skin()});
    f.write("neighbours/builds", std::vector<std::uint64_t>{nl.builds});
    f.write("neighbours/reference_position", flatten(nl.reference_position), 3);
    f.write("neighbours/reference_wall_position", nl.reference_wall_position);
    f.write("neighbours/pair_i", widen(nl.pairs.i));
    f.write("neighbours/pair_j", widen(nl.pairs.j));
    if (s.periodic)
    {
      f.write("neighbours/reference_cell", mat3(nl.reference_cell), 3);
      f.write("neighbours/pair_image", images(nl.pairs.image), 3);
    }
    write_history(f, "neighbours/pair_history", nl.pairs.history);
    for (std::size_t w = 0; w < nl.walls.size(); ++w)
    {
      const std::string g = "neighbours/wall" + std::to_string(w);
      f.create_group(g);
      f.write(g + "/particle", widen(nl.walls[w].particle));
      write_history(f, g + "/history", nl.walls[w].history);
    }
  }

  void save_state(const std::string &path, const SystemState &s)
  {
    write_atomically(path,
                     [&](const std::string &tmp)
                     {
                       Hdf5File f(tmp, Hdf5File::Mode::create);
                       write_state(f, s);
                     });
  }

  SystemState load_state(const std::string &path)
  {
    return read_state(Hdf5File(path, Hdf5File::Mode::read));
  }

  SystemState read_state(const Hdf5File &f)
  {
    const std::string &path = f.path();
    if (!f.exists("particles") || f.read_string_attribute("format") != kFormat)
      throw std::runtime_error("'" + path + "' is not a fe2dem DEM state file");
    const double version = f.read_finite_attribute("version");
    if (version != kVersion && version != 1)
      throw std::runtime_error("state file '" + path + "' has an unsupported format version");
    SystemState s;
    s.time = f.read_finite_attribute("time");
    s.step = std::uint64_t(f.read_finite_attribute("step"));
    s.broken_contacts = std::uint64_t(f.read_finite_attribute("broken_contacts"));
    s.protocol_stage =
        f.has_attribute("protocol_stage") ? f.read_string_attribute("protocol_stage") : "unknown";
    for (int k = 0; k < 11; ++k)
      *ledger_fields(s.ledger, k) =
          f.read_finite_attribute(std::string("ledger_") + kLedgerNames[k]);

    Particles &P = s.particles;
    P.radius = f.read_finite_doubles("particles/radius");
    const std::size_t n = P.radius.size();
    P.mass = checked(f.read_finite_doubles("particles/mass"), n, "particles/mass", path);
    P.inv_mass =
        checked(f.read_finite_doubles("particles/inv_mass"), n, "particles/inv_mass", path);
    P.inv_inertia =
        checked(f.read_finite_doubles("particles/inv_inertia"), n, "particles/inv_inertia", path);
    // early format-1 files had one material
    const auto material = version == 1 && !f.exists("particles/material")
                              ? std::vector<std::uint64_t>(n, 0)
                              : f.read_uints("particles/material");
    if (material.size() != n)
      throw std::runtime_error("state file '" + path +
                               "': 'particles/material' does not match "
                               "the particles (corrupt file?)");
    P.material.assign(material.begin(), material.end());
    for (std::size_t i = 0; i < n; ++i)
      if (!(P.radius[i] > 0 && P.mass[i] > 0))
        throw std::runtime_error("state file '" + path + "': particle " + std::to_string(i) +
                                 " has a radius or mass <= 0 (a damaged file?)");
    P.derive_inverse_radii();
    P.position =
        unflatten(f.read_finite_doubles("particles/position"), n, "particles/position", path);
    P.velocity =
        unflatten(f.read_finite_doubles("particles/velocity"), n, "particles/velocity", path);
    P.spin = unflatten(f.read_finite_doubles("particles/spin"), n, "particles/spin", path);
    P.force = unflatten(f.read_finite_doubles("particles/force"), n, "particles/force", path);
    P.torque = unflatten(f.read_finite_doubles("particles/torque"), n, "particles/torque", path);

    s.wall_position = f.read_finite_doubles("walls/position");
    const std::size_t n_walls = s.wall_position.size();
    s.wall_start_position = checked(f.read_finite_doubles("walls/start_position"), n_walls,
                                    "walls/start_position", path);
    s.wall_start_time =
        checked(f.read_finite_doubles("walls/start_time"), n_walls, "walls/start_time", path);
    s.wall_velocity =
        checked(f.read_finite_doubles("walls/velocity"), n_walls, "walls/velocity", path);
    s.wall_normal_force =
        checked(f.read_finite_doubles("walls/normal_force"), n_walls, "walls/normal_force", path);

    s.periodic = f.exists("cell");
    if (s.periodic)
    {
      s.cell = mat3(f.read_finite_doubles("cell/edges"), "cell/edges", path);
      s.velocity_gradient =
          mat3(f.read_finite_doubles("cell/velocity_gradient"), "cell/velocity_gradient", path);
    }
    if (version > 1)
      s.contact_moment = mat3(f.read_finite_doubles("contact_moment"), "contact_moment", path);

    NeighbourList &nl = s.neighbours;
    const double skin =
        checked(f.read_finite_doubles("neighbours/skin"), 1, "neighbours/skin", path)[0];
    const auto pair_i = f.read_uints("neighbours/pair_i");
    ContactHistory pair_history =
        read_history(f, "neighbours/pair_history", pair_i.size(), version);
    std::vector<WallList> walls(n_walls);
    std::vector<Effects> wall_effects;
    for (std::size_t w = 0; w < n_walls; ++w)
    {
      const std::string g = "neighbours/wall" + std::to_string(w);
      walls[w].particle = narrow(f.read_uints(g + "/particle"));
      walls[w].history = read_history(f, g + "/history", walls[w].particle.size(), version);
      wall_effects.push_back(walls[w].history.effects);
    }
    nl.init(skin, pair_history.effects, wall_effects);
    nl.builds = f.read_uints("neighbours/builds").at(0);
    nl.reference_position = unflatten(f.read_finite_doubles("neighbours/reference_position"), n,
                                      "reference_position", path);
    nl.reference_wall_position =
        checked(f.read_finite_doubles("neighbours/reference_wall_position"), n_walls,
                "reference_wall_position", path);
    nl.pairs.i = narrow(pair_i);
    nl.pairs.j = narrow(f.read_uints("neighbours/pair_j"));
    if (nl.pairs.j.size() != nl.pairs.i.size())
      throw std::runtime_error("state file '" + path + "': pair lists differ in length");
    for (std::size_t c = 0; c < nl.pairs.size(); ++c)
      if (nl.pairs.i[c] >= n || nl.pairs.j[c] >= n)
        throw std::runtime_error("state file '" + path + "': pair list names a particle beyond " +
                                 std::to_string(n) + " (corrupt file?)");
    if (s.periodic)
    {
      nl.reference_cell = mat3(f.read_finite_doubles("neighbours/reference_cell"),
                               "neighbours/reference_cell", path);
      nl.pairs.image = images(f.read_uints("neighbours/pair_image"), nl.pairs.size(), path);
    }
    nl.pairs.history = std::move(pair_history);
    nl.walls = std::move(walls);
    return s;
  }
} // namespace fe2dem::dem::io
