#include "loads.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fe2dem::fem
{
  namespace
  {
    std::string trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t\n");
      if (b == std::string::npos)
        return "";
      return s.substr(b, s.find_last_not_of(" \t\n") - b + 1);
    }

    std::vector<std::string> split(const std::string &s, char separator)
    {
      std::vector<std::string> parts;
      std::stringstream in(s);
      std::string part;
      while (std::getline(in, part, separator))
        parts.push_back(trim(part));
      return parts;
    }

    /// The ';'-separated entries of a condition list, each split at ':' into @p n_fields fields.
    std::vector<std::vector<std::string>> entries(const std::string &text, unsigned int n_fields,
                                                  const std::string &what,
                                                  const std::string &syntax)
    {
      std::vector<std::vector<std::string>> result;
      for (const auto &entry : split(text, ';'))
      {
        if (entry.empty())
          continue;
        auto fields = split(entry, ':');
        if (fields.size() != n_fields)
          throw std::runtime_error(what + ": entry '" + entry + "' should read '" + syntax +
                                   "' (entries are separated by ';')");
        result.push_back(fields);
      }
      return result;
    }

    double to_number(const std::string &s, const std::string &what)
    {
      std::size_t end = 0;
      double v = 0;
      try
      {
        v = std::stod(s, &end);
      }
      catch (const std::exception &)
      {
        end = 0;
      }
      if (end == 0 || trim(s.substr(end)) != "")
        throw std::runtime_error(what + ": '" + s + "' is not a number");
      return v;
    }

    dealii::types::boundary_id to_boundary_id(const std::string &s, const std::string &what)
    {
      const double v = to_number(s, what);
      if (v < 0 || v != static_cast<int>(v) || v >= dealii::numbers::internal_face_boundary_id)
        throw std::runtime_error(what + ": '" + s + "' is not a boundary id (an integer 0..254)");
      return static_cast<dealii::types::boundary_id>(v);
    }

    std::vector<bool> to_components(const std::string &s, const std::string &what)
    {
      std::vector<bool> mask(3, false);
      for (const char c : s)
      {
        if (c == ' ')
          continue;
        if (c < 'x' || c > 'z')
          throw std::runtime_error(what + ": components '" + s +
                                   "' must be letters among x, y, z (e.g. 'xy')");
        mask[c - 'x'] = true;
      }
      if (std::none_of(mask.begin(), mask.end(), [](bool b) { return b; }))
        throw std::runtime_error(what + ": no component given (e.g. 'x' or 'xyz')");
      return mask;
    }
  } // namespace

  LoadProgramme::LoadProgramme(const double constant)
      : table_values{constant}
  {
  }

  LoadProgramme LoadProgramme::parse(const std::string &text, const std::string &what)
  {
    LoadProgramme p;
    p.table_times.clear();
    p.table_values.clear();
    const auto points = split(text, ',');
    if (points.size() == 1 && split(points[0], ' ').size() == 1)
      return LoadProgramme(to_number(points[0], what));
    for (const auto &point : points)
    {
      std::istringstream in(point);
      std::string t, v, rest;
      in >> t >> v >> rest;
      if (v.empty() || !rest.empty())
        throw std::runtime_error(what + ": programme point '" + point +
                                 "' should read 'time value' (points separated by ',')");
      p.table_times.push_back(to_number(t, what));
      p.table_values.push_back(to_number(v, what));
      if (p.table_times.size() > 1 && !(p.table_times.back() > p.table_times.rbegin()[1]))
        throw std::runtime_error(what + ": programme times must increase ('" + text + "')");
    }
    return p;
  }

  double LoadProgramme::value(const double time) const
  {
    if (time <= table_times.front())
      return table_values.front();
    if (time >= table_times.back())
      return table_values.back();
    const auto upper = std::upper_bound(table_times.begin(), table_times.end(), time);
    const auto i = static_cast<std::size_t>(upper - table_times.begin());
    const double s = (time - table_times[i - 1]) / (table_times[i] - table_times[i - 1]);
    return (1 - s) * table_values[i - 1] + s * table_values[i];
  }

  bool LoadProgramme::is_affine() const
  {
    double scale = 0;
    for (const double v : table_values)
      scale = std::max(scale, std::abs(v));
    for (std::size_t i = 1; i < table_times.size(); ++i)
      if (std::abs(table_values[i] - value_on_line(table_times[i])) > 1e-12 * scale)
        return false;
    return true;
  }

  double LoadProgramme::slope() const
  {
    if (table_times.size() < 2)
      return 0.0;
    return (table_values.back() - table_values.front()) /
           (table_times.back() - table_times.front());
  }

  double LoadProgramme::value_on_line(const double time) const
  {
    return table_values.front() + slope() * (time - table_times.front());
  }

  std::vector<dealii::types::boundary_id> BoundaryConditions::boundary_ids() const
  {
    std::set<dealii::types::boundary_id> ids;
    for (const auto &c : displacement)
      ids.insert(c.boundary_id);
    for (const auto &c : traction)
      ids.insert(c.boundary_id);
    for (const auto &c : pressure)
      ids.insert(c.boundary_id);
    return {ids.begin(), ids.end()};
  }

  std::vector<double> BoundaryConditions::breakpoints() const
  {
    std::set<double> t;
    for (const auto &c : displacement)
      t.insert(c.programme.times().begin(), c.programme.times().end());
    for (const auto &c : traction)
      t.insert(c.programme.times().begin(), c.programme.times().end());
    for (const auto &c : pressure)
      t.insert(c.programme.times().begin(), c.programme.times().end());
    return {t.begin(), t.end()};
  }

  std::vector<DisplacementCondition> parse_displacement_conditions(const std::string &text,
                                                                   const std::string &what)
  {
    std::vector<DisplacementCondition> result;
    for (const auto &f : entries(text, 3, what, "boundary id: components: programme"))
      result.push_back({to_boundary_id(f[0], what), to_components(f[1], what),
                        LoadProgramme::parse(f[2], what)});
    return result;
  }

  std::vector<DisplacementCondition> parse_symmetry_conditions(const std::string &text,
                                                               const std::string &what)
  {
    std::vector<DisplacementCondition> result;
    for (const auto &f : entries(text, 2, what, "boundary id: normal component"))
    {
      const auto mask = to_components(f[1], what);
      if (std::count(mask.begin(), mask.end(), true) != 1)
        throw std::runtime_error(what + ": a symmetry plane has one normal component, not '" +
                                 f[1] + "'");
      result.push_back({to_boundary_id(f[0], what), mask, LoadProgramme(0.0)});
    }
    return result;
  }

  std::vector<TractionCondition> parse_traction_conditions(const std::string &text,
                                                           const unsigned int dim,
                                                           const std::string &what)
  {
    std::vector<TractionCondition> result;
    for (const auto &f : entries(text, 3, what, "boundary id: direction vector: programme"))
    {
      std::vector<double> direction;
      for (const auto &c : split(f[1], ' '))
        if (!c.empty())
          direction.push_back(to_number(c, what));
      if (direction.size() != dim)
        throw std::runtime_error(what + ": direction '" + f[1] + "' needs " + std::to_string(dim) +
                                 " components");
      result.push_back({to_boundary_id(f[0], what), direction, LoadProgramme::parse(f[2], what)});
    }
    return result;
  }

  std::vector<PressureCondition> parse_pressure_conditions(const std::string &text,
                                                           const std::string &what)
  {
    std::vector<PressureCondition> result;
    for (const auto &f : entries(text, 2, what, "boundary id: programme"))
      result.push_back({to_boundary_id(f[0], what), LoadProgramme::parse(f[1], what)});
    return result;
  }
} // namespace fe2dem::fem
