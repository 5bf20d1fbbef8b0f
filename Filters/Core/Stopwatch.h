// Stopwatch: wall-clock seconds for the timings stages report (never for decisions: outputs do not
// depend on time).
#ifndef tqm_Stopwatch_h
#define tqm_Stopwatch_h

#include <chrono>

namespace tqm
{

class Stopwatch
{
public:
  /// Seconds since construction or the last lap.
  double lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - this->Start).count();
    this->Start = now;
    return seconds;
  }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

} // namespace tqm

#endif
