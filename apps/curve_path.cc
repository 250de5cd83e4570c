#include "curve_path.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace fe2dem::apps
{
  namespace
  {
    const char *const kAxes = "xyz";

    /// The increment of the displacement gradient (relative to the committed cell) that takes
    /// the control strain from `from` to `to`. Normal components compose multiplicatively, so
    /// that the control strain stays the engineering strain (L - L0)/L0 of the start cell.
    dem::Mat3 increment_gradient(const PathSpec &p, double from, double to)
    {
      dem::Mat3 dG = dem::Mat3::Zero();
      const double stretch = (1 + to) / (1 + from) - 1;
      switch (p.kind)
      {
      case PathKind::uniaxial_stress:
      case PathKind::uniaxial_strain:
        dG(p.axis, p.axis) = stretch;
        break;
      case PathKind::isotropic:
        dG = stretch * dem::Mat3::Identity();
        break;
      case PathKind::simple_shear:
        dG(p.i, p.j) = to - from; // shears of one component add up exactly
        break;
      }
      return dG;
    }

    double control_stress(const PathSpec &p, const dem::Mat3 &s)
    {
      switch (p.kind)
      {
      case PathKind::isotropic:
        return s.trace() / 3;
      case PathKind::simple_shear:
        return 0.5 * (s(p.i, p.j) + s(p.j, p.i));
      default:
        return s(p.axis, p.axis);
      }
    }

    /// Uniaxial stress: every component but the axial one is held by the cell servo, the lateral
    /// normal ones at -lateral_stress (tension positive), the shears at 0.
    dem::rve::LoadSettings load_settings(const PathSpec &p)
    {
      if (p.kind != PathKind::uniaxial_stress)
        return p.load;
      dem::rve::LoadSettings s = dem::rve::LoadSettings::uniaxial_stress(
          p.axis, -p.lateral_stress, p.load.steps, p.load.relax_steps);
      s.strain_rate = p.load.strain_rate;
      s.min_steps = p.load.min_steps;
      return s;
    }

    std::uint64_t increment_steps(const PathSpec &p, const Increment &inc, double dt)
    {
      if (p.load.strain_rate > 0 && dt > 0)
      {
        const double d = increment_gradient(p, inc.from, inc.to).cwiseAbs().maxCoeff();
        return std::max<std::uint64_t>(p.load.min_steps,
                                       std::uint64_t(std::ceil(d / (p.load.strain_rate * dt))));
      }
      return std::max<std::uint64_t>(1, std::llround(double(p.load.steps) * inc.step_fraction));
    }

    // Byte buffers: fixed-width native values (all ranks run on the same machine type).
    struct Writer
    {
      std::vector<char> bytes;
      template <class T>
      void value(const T &v)
      {
        const char *c = reinterpret_cast<const char *>(&v);
        bytes.insert(bytes.end(), c, c + sizeof(T));
      }
      void text(const std::string &s)
      {
        value<std::uint64_t>(s.size());
        bytes.insert(bytes.end(), s.begin(), s.end());
      }
      template <class T>
      void list(const std::vector<T> &v)
      {
        value<std::uint64_t>(v.size());
        const char *c = reinterpret_cast<const char *>(v.data());
        bytes.insert(bytes.end(), c, c + v.size() * sizeof(T));
      }
    };

    struct Reader
    {
      const std::vector<char> &bytes;
      std::size_t at = 0;
      void need(std::size_t n)
      {
        if (at + n > bytes.size())
          throw std::runtime_error("a curve result buffer is truncated (rank mismatch?)");
      }
      template <class T>
      T value()
      {
        need(sizeof(T));
        T v;
        std::memcpy(&v, bytes.data() + at, sizeof(T));
        at += sizeof(T);
        return v;
      }
      std::string text()
      {
        const auto n = value<std::uint64_t>();
        need(n);
        std::string s(bytes.data() + at, n);
        at += n;
        return s;
      }
      template <class T>
      std::vector<T> list()
      {
        const auto n = value<std::uint64_t>();
        need(n * sizeof(T));
        std::vector<T> v(n);
        std::memcpy(v.data(), bytes.data() + at, n * sizeof(T));
        at += n * sizeof(T);
        return v;
      }
    };
  } // namespace

  std::string PathSpec::kind_name() const
  {
    switch (kind)
    {
    case PathKind::uniaxial_stress:
      return "uniaxial stress";
    case PathKind::uniaxial_strain:
      return "uniaxial strain";
    case PathKind::isotropic:
      return "isotropic";
    default:
      return "simple shear";
    }
  }

  std::string PathSpec::control_name() const
  {
    if (kind == PathKind::isotropic)
      return "eps_v/3";
    if (kind == PathKind::simple_shear)
      return std::string("gamma_") + kAxes[i] + kAxes[j];
    return std::string("eps_") + kAxes[axis] + kAxes[axis];
  }

  std::vector<Increment> plan_increments(const PathSpec &p)
  {
    std::vector<double> waypoints = {0};
    for (const double a : p.amplitudes)
    {
      waypoints.push_back(a);
      waypoints.push_back(0);
    }
    if (!p.amplitudes.empty())
      waypoints.pop_back();
    waypoints.push_back(p.strain);
    const double first = std::abs(waypoints[1]);
    if (!(first > 0) || p.increments == 0)
      throw std::invalid_argument("path '" + p.name +
                                  "' does not move: give it a non-zero Strain (or first "
                                  "amplitude) and Increments > 0");
    for (const double w : waypoints)
      if (w <= -1)
        throw std::invalid_argument("path '" + p.name + "': a strain of " + std::to_string(w) +
                                    " collapses the cell; strains must stay above -1");
    const double size = first / double(p.increments);
    std::vector<Increment> plan;
    for (std::size_t l = 1; l < waypoints.size(); ++l)
    {
      const double a = waypoints[l - 1], b = waypoints[l];
      if (a == b)
        continue;
      const auto n =
          std::max<std::size_t>(1, std::size_t(std::ceil(std::abs(b - a) / size - 1e-9)));
      for (std::size_t k = 0; k < n; ++k)
        plan.push_back({a + (b - a) * double(k) / double(n),
                        k + 1 == n ? b : a + (b - a) * double(k + 1) / double(n),
                        std::abs(b - a) / double(n) / size, -1});
    }
    for (const HealingEvent &h : p.healing)
    {
      auto it = std::find_if(plan.begin(), plan.end(),
                             [&](const Increment &inc)
                             {
                               return (inc.from < h.strain && h.strain <= inc.to) ||
                                      (inc.to <= h.strain && h.strain < inc.from);
                             });
      if (h.strain == 0 || it == plan.end())
        throw std::invalid_argument(
            "path '" + p.name + "': the healing strain " + std::to_string(h.strain) +
            (h.strain == 0 ? " is the start (set the path's Adhesion instead)"
                           : " is never reached (check its sign: strains are tension positive)"));
      if (h.strain != it->to)
      {
        // split so that the healing happens exactly at its strain, at the path's strain rate
        const Increment whole = *it;
        const double part = (h.strain - whole.from) / (whole.to - whole.from);
        *it = {whole.from, h.strain, whole.step_fraction * part, -1};
        it =
            plan.insert(it + 1, {h.strain, whole.to, whole.step_fraction * (1 - part), whole.heal});
        --it;
      }
      it->heal = h.adhesion;
    }
    return plan;
  }

  PathResult run_path(dem::rve::MaterialPoint &point, const PathSpec &p,
                      const std::function<void(std::uint64_t)> &progress)
  {
    PathResult r;
    r.path = p.name;
    r.internal_names = dem::rve::InternalVariables::names();
    const std::vector<Increment> plan = plan_increments(p);
    if (p.adhesion >= 0)
    {
      point.set_adhesion(p.adhesion);
      point.commit();
    }
    const dem::rve::LoadSettings base = load_settings(p);
    auto record = [&](double control, const dem::Mat3 &stress, std::uint64_t steps)
    {
      r.control_strain.push_back(control);
      r.control_stress.push_back(control_stress(p, stress));
      const dem::Mat3 G = point.strain_from_start();
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
        {
          r.displacement_gradient.push_back(G(a, b));
          r.stress.push_back(stress(a, b));
        }
      const std::vector<double> v = point.internal_variables().values();
      r.internal.insert(r.internal.end(), v.begin(), v.end());
      r.steps.push_back(steps);
      const std::size_t row = r.rows() - 1;
      if (p.tangent && row % p.tangent_interval == 0)
      {
        const dem::rve::Matrix6 C = point.tangent(p.tangent_method, p.tangent_settings);
        r.tangent_rows.push_back(row);
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b < 6; ++b)
            r.tangents.push_back(C(a, b));
      }
    };
    record(0, point.stress(), 0);
    for (std::size_t k = 0; k < plan.size(); ++k)
    {
      const Increment &inc = plan[k];
      dem::rve::LoadSettings s = base;
      s.steps = increment_steps(p, inc, 0);
      const std::uint64_t before = point.system().step_count();
      dem::Mat3 stress;
      try
      {
        stress = point.apply(increment_gradient(p, inc.from, inc.to), s);
      }
      catch (const dem::SimulationDiverged &e)
      {
        r.status = "diverged at increment " + std::to_string(k + 1) + ": " + e.what();
        break;
      }
      const std::uint64_t steps = point.system().step_count() - before;
      point.commit();
      record(inc.to, stress, steps);
      if (inc.heal >= 0)
      {
        point.set_adhesion(inc.heal);
        point.commit();
      }
      progress(steps);
    }
    return r;
  }

  std::uint64_t estimated_steps(const PathSpec &p, double dt)
  {
    std::uint64_t total = 0;
    const std::vector<Increment> plan = plan_increments(p);
    for (const Increment &inc : plan)
      total += increment_steps(p, inc, dt) + p.load.relax_steps;
    if (p.tangent && p.tangent_method == dem::rve::TangentMethod::perturbation)
      total += (plan.size() / p.tangent_interval + 1) * p.tangent_settings.steps *
               (p.tangent_settings.central ? 12 : 6);
    return total;
  }

  std::vector<char> PathResult::to_bytes() const
  {
    Writer w;
    w.text(path);
    w.text(sample);
    w.value(particles);
    w.value(seed);
    w.value(sigma0);
    w.value<std::uint64_t>(internal_names.size());
    for (const std::string &n : internal_names)
      w.text(n);
    w.list(control_strain);
    w.list(control_stress);
    w.list(displacement_gradient);
    w.list(stress);
    w.list(internal);
    w.list(steps);
    w.list(tangent_rows);
    w.list(tangents);
    w.text(status);
    return std::move(w.bytes);
  }

  PathResult PathResult::from_bytes(const std::vector<char> &bytes)
  {
    Reader rd{bytes};
    PathResult r;
    r.path = rd.text();
    r.sample = rd.text();
    r.particles = rd.value<std::uint64_t>();
    r.seed = rd.value<std::uint64_t>();
    r.sigma0 = rd.value<double>();
    r.internal_names.resize(rd.value<std::uint64_t>());
    for (std::string &n : r.internal_names)
      n = rd.text();
    r.control_strain = rd.list<double>();
    r.control_stress = rd.list<double>();
    r.displacement_gradient = rd.list<double>();
    r.stress = rd.list<double>();
    r.internal = rd.list<double>();
    r.steps = rd.list<std::uint64_t>();
    r.tangent_rows = rd.list<std::uint64_t>();
    r.tangents = rd.list<double>();
    r.status = rd.text();
    return r;
  }
} // namespace fe2dem::apps
