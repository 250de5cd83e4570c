#include "elastic_range.h"

#include <algorithm>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <type_traits>

namespace fe2dem::coupling
{
  namespace
  {
    constexpr unsigned int components(int dim)
    {
      return dim == 2 ? 3 : 6;
    }
  } // namespace

  template <int dim>
  void ElasticRange<dim>::start(const Strain &strain, const Stress &s, const Stiffness &tangent,
                                const bool at_reversal, const double tolerance)
  {
    is_open = true;
    is_trusted = at_reversal;
    unloading_increments = 0;
    lower = upper = strain;
    stiffness = tangent;
    const double stiffness_norm = tangent.norm();
    slack = stiffness_norm > 0 ? tolerance * s.norm() / stiffness_norm : 0.0;
    last = strain;
    stress = s;
  }

  template <int dim>
  double ElasticRange<dim>::observe(const Strain &strain, const Stress &s, const Stiffness &tangent,
                                    const double tolerance)
  {
    if (!is_open)
    {
      start(strain, s, tangent, false, tolerance);
      step = Strain();
      return 0.0;
    }
    const Strain increment = strain - last;
    // A reversal proves reversibility only if it is large enough for a stiffness change of 10 %
    // on reversing (a plastic point's) to show above the tolerance: |d eps| >= 10 x the widening.
    const double largest = largest_component<dim>(increment);
    const bool reversal = increment * step < 0 && largest >= 10 * slack;
    const bool unloading = stress * increment < 0;
    const double scale = std::max(s.norm(), stress.norm());
    const Stress miss = s - predict(strain);
    const double error = scale > 0 ? miss.norm() / scale
                                   : (miss.norm() > 0 ? std::numeric_limits<double>::max() : 0);
    // Powell's symmetric Broyden update: the model then reproduces this increment's stress change
    // exactly (also when it missed it: the next range starts from what this increment measured)
    // and stays symmetric if the point's tangent was (a frozen point's tangent goes to CG)
    const double norm = increment * increment;
    if (norm > 0)
      stiffness +=
          (dealii::outer_product(miss, increment) + dealii::outer_product(increment, miss)) / norm -
          (miss * increment) / (norm * norm) * dealii::outer_product(increment, increment);
    if (error <= tolerance)
    {
      for (unsigned int c = 0; c < components(dim); ++c)
      {
        const auto index = Strain::unrolled_to_component_indices(c);
        lower[index] = std::min(lower[index], strain[index]);
        upper[index] = std::max(upper[index], strain[index]);
      }
      is_trusted = is_trusted || reversal;
      unloading_increments = unloading ? std::min(unloading_increments + 1, 2u) : 0;
      last = strain;
      stress = s;
    }
    else
      start(strain, s, stiffness, reversal, tolerance);
    if (largest > 0) // a held step leaves the direction a reversal is measured against
      step = increment;
    return error;
  }

  template <int dim>
  bool ElasticRange<dim>::covers(const Strain &strain, const bool extrapolate) const
  {
    const bool branch = extrapolate && unloads();
    if (!is_open || !(is_trusted || branch))
      return false;
    const bool onward = branch && predict(strain).norm() < stress.norm();
    for (unsigned int c = 0; c < components(dim); ++c)
    {
      const auto index = Strain::unrolled_to_component_indices(c);
      double below = lower[index] - slack, above = upper[index] + slack;
      if (onward) // as far again as the branch reaches, in its direction
      {
        const double reach = upper[index] - lower[index];
        if (step[index] < 0)
          below -= reach;
        else if (step[index] > 0)
          above += reach;
      }
      if (strain[index] < below || strain[index] > above)
        return false;
    }
    return true;
  }

  namespace
  {
    template <typename T>
    void write(std::ostream &out, const T &value)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      out.write(reinterpret_cast<const char *>(&value), sizeof value);
    }

    template <typename T>
    void read(std::istream &in, T &value)
    {
      in.read(reinterpret_cast<char *>(&value), sizeof value);
    }
  } // namespace

  template <int dim>
  void ElasticRange<dim>::save(std::ostream &out) const
  {
    // (the unloading count in the trust byte's upper bits: records written before it read as 0)
    const unsigned char flags[2] = {
        is_open, static_cast<unsigned char>(is_trusted | unloading_increments << 1)};
    write(out, flags);
    for (const Strain *t : {&lower, &upper, &last, &step, &stress})
      write(out, *t);
    write(out, slack);
    write(out, stiffness);
  }

  template <int dim>
  void ElasticRange<dim>::load(std::istream &in)
  {
    unsigned char flags[2] = {};
    read(in, flags);
    for (Strain *t : {&lower, &upper, &last, &step, &stress})
      read(in, *t);
    read(in, slack);
    read(in, stiffness);
    if (!in || flags[0] > 1 || flags[1] > (1 | 2 << 1))
      throw std::runtime_error("checkpoint: a damaged record of a point's elastic range");
    is_open = flags[0];
    is_trusted = flags[1] & 1;
    unloading_increments = flags[1] >> 1;
  }

  template class ElasticRange<2>;
  template class ElasticRange<3>;
} // namespace fe2dem::coupling
