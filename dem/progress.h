#pragma once
// A progress line on stderr (steps/s and ETA) for runs that take more than a few seconds.
#include <chrono>
#include <cstdint>
#include <string>

namespace fe2dem::dem
{
  class Progress
  {
  public:
    Progress(std::string label, std::uint64_t total_steps, bool enabled = true);
    /// Cheap to call every step: looks at the clock only every 256 steps.
    void update(std::uint64_t done)
    {
      if (enabled_ && (done & 255u) == 0)
        report(done, false);
    }
    void finish(std::uint64_t done);

  private:
    void report(std::uint64_t done, bool final);
    using Clock = std::chrono::steady_clock;
    std::string label_;
    std::uint64_t total_;
    bool enabled_;
    Clock::time_point start_, last_;
    bool printed_ = false;
  };
} // namespace fe2dem::dem
