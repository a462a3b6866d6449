// The points and seeds of reproduce (see points.h).
#include "ui/reproduce/points.h"

#include <algorithm>

namespace crawlerlab::cli {

std::vector<int> fig3_suckers(bool quick) {
  return quick ? std::vector<int>{5, 8, 12, 20} : std::vector<int>{5, 8, 10, 12, 15, 20, 25, 30};
}

std::vector<ArchSpec> fig3_specs(bool quick) {
  std::vector<ArchSpec> specs;
  for (int ns : fig3_suckers(quick)) {
    specs.push_back({ArchKind::hive, ns, 1});
    // The paper's distributed training did not converge beyond 15 suckers.
    if (ns <= 15) specs.push_back({ArchKind::distributed, ns, 1});
    for (ArchKind k : {ArchKind::cc, ArchKind::cc_hive})
      for (int c : {2, 3, 4})
        if (ns % c == 0 && ns / c <= 10) specs.push_back({k, ns, c});  // 2^9 x 2^10 tables at most
    // Central's 2^(Ns-1) x 2^Ns table, keyed (it holds the rows it visits); the paper's
    // training failed beyond 15.
    if (ns <= 12 || (!quick && ns == 15)) specs.push_back({ArchKind::central, ns, 1});
    // Table 1's footnote: "10 or 15 suckers per control center"; 15 at Ns = 30, K = 2.
    if (!quick && ns == 30)
      for (ArchKind k : {ArchKind::cc, ArchKind::cc_hive}) specs.push_back({k, ns, 2});
  }
  return specs;
}

int fig3_seeds(const ArchSpec& a, const ReproduceOptions& o) {
  const bool big = (a.kind == ArchKind::central && a.suckers > 12) || (has_centers(a.kind) && a.suckers / a.centers >= 15);
  if (big) return std::min(o.seeds, o.seeds_big);
  const bool core = a.suckers <= 12 ? a.kind == ArchKind::hive || a.kind == ArchKind::distributed ||
                                          a.kind == ArchKind::central || (a.kind == ArchKind::cc && a.centers == 2)
                                    : a.kind == ArchKind::distributed && a.suckers == 15;
  return core ? o.seeds : std::min(o.seeds, o.seeds_rest);
}

std::vector<ArchSpec> ns12_specs(bool) {
  return {{ArchKind::hive, 12, 1}, {ArchKind::distributed, 12, 1}, {ArchKind::cc_hive, 12, 2}, {ArchKind::cc, 12, 2},
          {ArchKind::central, 12, 1}};
}

// Every learner the paper shows but central, whose 2^11 x 2^12 table takes minutes per periodicity.
std::vector<ArchSpec> periodicity_learners(bool quick) {
  if (quick) return {{ArchKind::hive, 12, 1}, {ArchKind::cc, 12, 2}};
  return {{ArchKind::hive, 12, 1}, {ArchKind::distributed, 12, 1}, {ArchKind::cc_hive, 12, 2}, {ArchKind::cc, 12, 2}};
}

std::vector<int> periodicity_wavelengths(bool quick) {
  return quick ? std::vector<int>{6, 12, 24} : std::vector<int>{3, 4, 6, 8, 10, 12, 16, 20, 24};
}

int periodicity_seeds(const ReproduceOptions& o) { return std::min(o.seeds, o.seeds_rest); }

}  // namespace crawlerlab::cli
