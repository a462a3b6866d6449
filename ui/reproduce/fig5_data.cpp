// Fig. 5's redundancy summary (see fig5_data.h).
#include "ui/reproduce/fig5_data.h"

namespace crawlerlab::cli {

Fig5Row fig5_row(const std::string& label, const PolicySet& set) {
  const auto& ps = set.policies();
  const StoredPolicy& mf = ps[static_cast<size_t>(set.most_frequent())];
  const StoredPolicy& best = ps[static_cast<size_t>(set.best())];
  Fig5Row r;
  r.label = label;
  r.stored = set.total();
  r.unique = ps.size();
  r.most_frequent_multiplicity = mf.multiplicity;
  r.most_frequent_velocity = mf.velocity;
  r.best_multiplicity = best.multiplicity;
  r.best_velocity = best.velocity;
  r.histogram = speed_histogram(set, kFig5Bins);
  return r;
}

}  // namespace crawlerlab::cli
