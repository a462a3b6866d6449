// The one wall clock of CrawlerLab's timings (training and evaluation seconds, checkpoint
// intervals, progress and time-left estimates, the lab's episode rate). Timings are reported,
// never fed back into a result, so no number depends on it.
#pragma once

#include <chrono>

namespace crawlerlab {

// Seconds on a monotonic clock from an arbitrary origin: only differences mean anything.
inline double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace crawlerlab
