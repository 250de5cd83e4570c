#include "curve_writer.h"

#include "csv_rows.h"

#include <iomanip>
#include <stdexcept>

namespace fe2dem::dem::io
{
  CurveWriter::CurveWriter(const std::string &path, const std::vector<Wall> &walls, bool append,
                           std::uint64_t from_step)
  {
    if (append)
      drop_rows_after_step(path, from_step, 1);
    out_.open(path, append ? std::ios::app : std::ios::trunc);
    if (!out_)
      throw std::runtime_error("cannot write '" + path + "'");
    out_ << std::setprecision(10);
    if (append)
      return;
    out_ << "time,step,sxx,syy,szz,sxy,sxz,syz";
    for (const Wall &w : walls)
      out_ << ",wall_" << w.name() << "_position,wall_" << w.name() << "_force";
    out_ << ",coordination,coordination_no_rattlers,rattlers,contacts,wall_contacts,"
            "broken_contacts,solid_fraction,volume,kinetic,rotational,stored_normal,"
            "stored_springs,work_in,dissipated_viscous,dissipated_plastic,dissipated_friction,"
            "dissipated_background,energy_residual\n";
    out_.flush();
  }

  void CurveWriter::write(const System &system, const Observables &o)
  {
    const Mat3 &s = o.stress;
    out_ << o.time << ',' << system.step_count() << ',' << s(0, 0) << ',' << s(1, 1) << ','
         << s(2, 2) << ',' << s(0, 1) << ',' << s(0, 2) << ',' << s(1, 2);
    for (const Wall &w : system.walls())
      out_ << ',' << w.position << ',' << w.normal_force;
    out_ << ',' << o.coordination << ',' << o.coordination_without_rattlers << ',' << o.rattlers
         << ',' << o.contacts << ',' << o.wall_contacts << ',' << system.broken_contacts() << ','
         << o.solid_fraction << ',' << o.volume << ',' << o.kinetic << ',' << o.rotational << ','
         << o.stored_normal << ',' << o.stored_springs << ',' << o.work_in << ',' << o.viscous
         << ',' << o.plastic << ',' << o.friction << ',' << o.background << ',' << o.energy_residual
         << '\n';
    out_.flush();
  }
} // namespace fe2dem::dem::io
