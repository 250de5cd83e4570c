#pragma once
// curve.csv: one row per output interval with named columns (time, stress tensor, each wall's
// position and force, coordination, solid fraction, energies and dissipated work).
#include "../observables.h"

#include <cstdint>
#include <fstream>
#include <string>

namespace fe2dem::dem::io
{
  class CurveWriter
  {
  public:
    /// Appends to an existing file when `append` (a run continued from a state at step
    /// `from_step`), else writes the header. Rows beyond from_step, which a run killed after
    /// that state wrote, and a half-written last row are dropped first: the continued curve is
    /// the uninterrupted run's.
    CurveWriter(const std::string &path, const std::vector<Wall> &walls, bool append,
                std::uint64_t from_step = 0);
    void write(const System &system, const Observables &o);

  private:
    std::ofstream out_;
  };
} // namespace fe2dem::dem::io
