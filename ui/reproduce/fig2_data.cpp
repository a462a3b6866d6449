// Fig. 2's learning-curve segments (see fig2_data.h).
#include "ui/reproduce/fig2_data.h"

#include <algorithm>
#include <cmath>

namespace crawlerlab::cli {

Fig2Curve fig2_curve(const std::vector<CurveRow>& curve) {
  Fig2Curve c;
  const size_t tables = curve.empty() ? 0 : curve.front().g.size();
  c.steps_per_episode = curve.empty() ? 0 : curve.front().steps;
  int key = -1;
  for (size_t e = 0; e < curve.size(); ++e) {
    const CurveRow& row = curve[e];
    const int k = row.phase == TrainPhase::training ? row.attempt : 0;
    if (k != key) {
      if (row.phase == TrainPhase::exploration) c.plateau_episode = static_cast<double>(e);
      key = k;
      c.segments.push_back({k, {}, std::vector<std::vector<double>>(tables)});
    }
    CurveSegment& s = c.segments.back();
    s.episode.push_back(static_cast<double>(e + 1));
    for (size_t t = 0; t < tables; ++t) s.g[t].push_back(row.g[t]);
    for (double g : row.g) {
      c.g_min = std::min(c.g_min, g);
      c.g_max = std::max(c.g_max, g);
    }
  }
  return c;
}

}  // namespace crawlerlab::cli
