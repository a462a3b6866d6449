// The learning-rate and exploration schedule of docs/model.md, "Training protocol": linear from a start value
// at episode 1 to an end value at episode `episodes`, constant afterwards.
#pragma once

namespace crawlerlab {

struct LinearSchedule {
  double start = 0.9, end = 0.001;
  int episodes = 1000;  // the episode at which `end` is reached

  // The value at episode e (1-based).
  double at(int e) const {
    if (episodes <= 1 || e >= episodes) return end;
    if (e <= 1) return start;
    return start + (end - start) * static_cast<double>(e - 1) / static_cast<double>(episodes - 1);
  }
};

}  // namespace crawlerlab
