#pragma once
// Time of one stage of the analysis, wall clock and CPU time (user + system of all threads, and
// of child processes waited for in the stage, e.g. ffmpeg): on a shared machine the wall time
// says how long the user waited, the CPU time what the stage costs.
#include <sys/resource.h>

#include <chrono>
#include <string>
#include <vector>

namespace skjump {

struct StageTime {
  std::string stage;
  double seconds = 0;      // wall clock
  double cpu_seconds = 0;  // CPU time, with waited-for children
};

// User + system CPU seconds of this process and its waited-for children so far.
inline double CpuSeconds() {
  double seconds = 0;
  for (const int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage{};
    getrusage(who, &usage);
    seconds += usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  return seconds;
}

// Appends the stage's time to `times` when it goes out of scope.
class StageTimer {
 public:
  StageTimer(std::vector<StageTime>& times, std::string stage) : times_(times), stage_(std::move(stage)) {}
  ~StageTimer() {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
    times_.push_back({stage_, elapsed.count(), CpuSeconds() - cpu_start_});
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  std::vector<StageTime>& times_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double cpu_start_ = CpuSeconds();
};

}  // namespace skjump
