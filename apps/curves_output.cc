#include "curves_output.h"

#include "dem/io/atomic_write.h"
#include "dem/io/hdf5_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fe2dem::apps
{
  namespace
  {
    const char *const kVoigt[6] = {"xx", "yy", "zz", "yz", "xz", "xy"};
    const int kVoigtIndex[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};

    std::vector<std::string> quantity_names(const PathResult &r)
    {
      std::vector<std::string> n = {"control_strain", "control_stress",
                                    "control_stress_over_sigma0"};
      for (const char *c : kVoigt)
        n.push_back(std::string("eps_") + c);
      for (const char *c : kVoigt)
        n.push_back(std::string("sig_") + c);
      n.insert(n.end(), r.internal_names.begin(), r.internal_names.end());
      n.push_back("steps");
      return n;
    }

    /// Row `k` of a result in the order of quantity_names: strain = sym(G), stresses in Pa.
    std::vector<double> quantities(const PathResult &r, std::size_t k)
    {
      std::vector<double> q = {r.control_strain[k], r.control_stress[k],
                               r.control_stress[k] / r.sigma0};
      const double *G = &r.displacement_gradient[9 * k], *S = &r.stress[9 * k];
      for (const auto &ij : kVoigtIndex)
        q.push_back(0.5 * (G[3 * ij[0] + ij[1]] + G[3 * ij[1] + ij[0]]));
      for (const auto &ij : kVoigtIndex)
        q.push_back(S[3 * ij[0] + ij[1]]);
      const std::size_t m = r.internal_names.size();
      q.insert(q.end(), r.internal.begin() + k * m, r.internal.begin() + (k + 1) * m);
      q.push_back(double(r.steps[k]));
      return q;
    }

    /// Mean, sample standard deviation (0 for one sample), min and max over the samples of one
    /// RVE size, row by row; a sample that ended early counts only where it has the row.
    struct Statistics
    {
      std::vector<std::string> names;
      std::vector<std::uint64_t> samples;      ///< per row
      std::vector<double> mean, std, min, max; ///< names.size() per row
    };

    Statistics statistics(const std::vector<const PathResult *> &runs)
    {
      Statistics s;
      s.names = quantity_names(*runs.front());
      const std::size_t m = s.names.size();
      std::size_t rows = 0;
      for (const PathResult *r : runs)
        rows = std::max(rows, r->rows());
      for (std::size_t k = 0; k < rows; ++k)
      {
        std::vector<std::vector<double>> q;
        for (const PathResult *r : runs)
          if (k < r->rows())
            q.push_back(quantities(*r, k));
        s.samples.push_back(q.size());
        for (std::size_t c = 0; c < m; ++c)
        {
          double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
          for (const auto &v : q)
          {
            sum += v[c];
            lo = std::min(lo, v[c]);
            hi = std::max(hi, v[c]);
          }
          const double mean = sum / double(q.size());
          double var = 0;
          for (const auto &v : q)
            var += (v[c] - mean) * (v[c] - mean);
          s.mean.push_back(mean);
          s.std.push_back(q.size() > 1 ? std::sqrt(var / double(q.size() - 1)) : 0.0);
          s.min.push_back(lo);
          s.max.push_back(hi);
        }
      }
      return s;
    }

    /// The runs of one path grouped by RVE size (ascending), seeds in result order.
    std::map<std::uint64_t, std::vector<const PathResult *>>
    by_size(const std::string &path, const std::vector<PathResult> &results)
    {
      std::map<std::uint64_t, std::vector<const PathResult *>> groups;
      for (const PathResult &r : results)
        if (r.path == path && r.rows() > 0)
          groups[r.particles].push_back(&r);
      return groups;
    }

    std::string join(const std::vector<double> &v)
    {
      std::ostringstream s;
      s << std::setprecision(17);
      for (std::size_t k = 0; k < v.size(); ++k)
        s << (k ? ", " : "") << v[k];
      return s.str();
    }

    std::string sample_group(const PathResult &r)
    {
      return r.path + "/" + r.sample;
    }
  } // namespace

  void write_curves_h5(const std::string &file, const std::vector<PathSpec> &paths,
                       const std::vector<PathResult> &results)
  {
    dem::io::write_atomically(
        file,
        [&](const std::string &tmp)
        {
          dem::io::Hdf5File h5(tmp, dem::io::Hdf5File::Mode::create);
          std::string names;
          for (const PathSpec &p : paths)
            names += (names.empty() ? "" : ", ") + p.name;
          h5.write_attribute("format", "fe2dem curves 1");
          h5.write_attribute("paths", names);
          h5.write_attribute("conventions",
                             "tension positive; strain = sym(displacement gradient from the "
                             "prepared sample); Cauchy stress [Pa]; tensors as rows of 9 "
                             "(row-major); tangents as rows of 36: 6x6 Voigt (xx,yy,zz,yz,xz,xy), "
                             "engineering shear strains");
          for (const PathSpec &p : paths)
          {
            h5.create_group(p.name);
            auto attr = [&](const char *n, const auto &v)
            { h5.write_attribute(p.name + "/" + n, v); };
            attr("kind", p.kind_name());
            attr("control", p.control_name());
            attr("axis", std::string(1, "xyz"[p.axis]));
            attr("shear_component", std::string{"xyz"[p.i], "xyz"[p.j]});
            attr("strain", p.strain);
            attr("amplitudes", join(p.amplitudes));
            attr("lateral_stress", p.lateral_stress);
            attr("increments", double(p.increments));
            attr("steps_per_increment", double(p.load.steps));
            attr("strain_rate", p.load.strain_rate);
            attr("relaxation_steps", double(p.load.relax_steps));
            attr("adhesion", p.adhesion);
            std::vector<double> at, kc;
            for (const HealingEvent &h : p.healing)
            {
              at.push_back(h.strain);
              kc.push_back(h.adhesion);
            }
            attr("healing_strains", join(at));
            attr("healing_adhesion", join(kc));
            attr("tangent", !p.tangent ? std::string("none")
                            : p.tangent_method == dem::rve::TangentMethod::perturbation
                                ? std::string("perturbation")
                                : std::string("contact network"));
            attr("tangent_interval", double(p.tangent_interval));

            for (const auto &[size, runs] : by_size(p.name, results))
            {
              const Statistics s = statistics(runs);
              const std::string g = p.name + "/statistics_n" + std::to_string(size);
              h5.create_group(g);
              h5.write(g + "/samples", s.samples);
              h5.write(g + "/mean", s.mean, s.names.size());
              h5.write(g + "/std", s.std, s.names.size());
              h5.write(g + "/min", s.min, s.names.size());
              h5.write(g + "/max", s.max, s.names.size());
              std::string columns;
              for (const std::string &n : s.names)
                columns += (columns.empty() ? "" : ",") + n;
              h5.write_attribute(g + "/columns", columns);
              h5.write_attribute(g + "/particles", double(size));
            }
          }
          for (const PathResult &r : results)
          {
            const std::string g = sample_group(r);
            h5.create_group(g);
            h5.write_attribute(g + "/particles", double(r.particles));
            h5.write_attribute(g + "/seed", double(r.seed));
            h5.write_attribute(g + "/sigma0", r.sigma0);
            h5.write_attribute(g + "/status", r.status);
            h5.write(g + "/control_strain", r.control_strain);
            h5.write(g + "/control_stress", r.control_stress);
            h5.write(g + "/displacement_gradient", r.displacement_gradient, 9);
            std::vector<double> strain(r.displacement_gradient.size());
            for (std::size_t k = 0; k < r.rows(); ++k)
              for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                  strain[9 * k + 3 * a + b] = 0.5 * (r.displacement_gradient[9 * k + 3 * a + b] +
                                                     r.displacement_gradient[9 * k + 3 * b + a]);
            h5.write(g + "/strain", strain, 9);
            h5.write(g + "/stress", r.stress, 9);
            h5.write(g + "/steps", r.steps);
            h5.write(g + "/tangent_rows", r.tangent_rows);
            h5.write(g + "/tangent", r.tangents, 36);
            h5.create_group(g + "/internal");
            const std::size_t m = r.internal_names.size();
            for (std::size_t c = 0; c < m; ++c)
            {
              std::vector<double> v(r.rows());
              for (std::size_t k = 0; k < r.rows(); ++k)
                v[k] = r.internal[k * m + c];
              h5.write(g + "/internal/" + r.internal_names[c], v);
            }
          }
        });
  }

  void write_curves_csv(const std::string &file, const PathSpec &path,
                        const std::vector<PathResult> &results)
  {
    const auto groups = by_size(path.name, results);
    if (groups.empty())
      return;
    bool spread = false;
    for (const auto &g : groups)
      spread = spread || g.second.size() > 1;
    dem::io::write_stream_atomically(
        file,
        [&](std::ostream &out)
        {
          out << std::setprecision(10);
          const std::vector<std::string> names = quantity_names(*groups.begin()->second.front());
          out << "particles,samples,row";
          for (const std::string &n : names)
          {
            out << ',' << n;
            if (spread)
              out << ',' << n << "_std," << n << "_min," << n << "_max";
          }
          out << '\n';
          for (const auto &[size, runs] : groups)
          {
            const Statistics s = statistics(runs);
            for (std::size_t k = 0; k < s.samples.size(); ++k)
            {
              out << size << ',' << s.samples[k] << ',' << k;
              for (std::size_t c = 0; c < names.size(); ++c)
              {
                const std::size_t i = k * names.size() + c;
                out << ',' << s.mean[i];
                if (spread)
                  out << ',' << s.std[i] << ',' << s.min[i] << ',' << s.max[i];
              }
              out << '\n';
            }
          }
        });
  }
} // namespace fe2dem::apps
