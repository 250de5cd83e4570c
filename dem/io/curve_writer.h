#pragma once
// curve.csv: one row per output interval with named columns (time, stress tensor, each wall's
// position and force, coordination, solid fraction, energies and dissipated work).
#include "../observables.h"

#include <fstream>
#include <string>

namespace fe2dem::dem::io
{
  class CurveWriter
  {
  public:
    /// Appends to an existing file when `append` (a continued run), else writes the header.
    CurveWriter(const std::string &path, const std::vector<Wall> &walls, bool append);
    void write(const System &system, const Observables &o);

  private:
    std::ofstream out_;
  };
} // namespace fe2dem::dem::io
