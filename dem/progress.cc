#include "progress.h"

#include <cstdio>

namespace fe2dem::dem
{
  Progress::Progress(std::string label, std::uint64_t total_steps, bool enabled)
      : label_(std::move(label))
      , total_(total_steps)
      , enabled_(enabled)
      , start_(Clock::now())
      , last_(start_)
  {
  }

  void Progress::report(std::uint64_t done, bool final)
  {
    const auto now = Clock::now();
    const double since_last = std::chrono::duration<double>(now - last_).count();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    // Stay silent for short runs; then refresh every 2 s.
    if (!final && (elapsed < 3.0 || since_last < 2.0))
      return;
    if (final && !printed_)
      return;
    last_ = now;
    printed_ = true;
    const double rate = done / (elapsed > 0 ? elapsed : 1e-9);
    const double eta = rate > 0 ? double(total_ - done) / rate : 0;
    std::fprintf(
        stderr, "\r%s: step %llu/%llu (%.0f%%), %.3g steps/s, elapsed %.0f s, ETA %.0f s   %s",
        label_.c_str(), (unsigned long long)done, (unsigned long long)total_,
        100.0 * double(done) / double(total_ ? total_ : 1), rate, elapsed, eta, final ? "\n" : "");
    std::fflush(stderr);
  }

  void Progress::finish(std::uint64_t done)
  {
    if (enabled_)
      report(done, true);
  }
} // namespace fe2dem::dem
