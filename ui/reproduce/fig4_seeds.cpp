// Fig. 4 over seeds (see figure_seeds.h).
#include <sstream>

#include "engine/random.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "render/category_plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/ensemble.h"
#include "ui/reproduce/fig4_data.h"
#include "ui/reproduce/figure_image.h"
#include "ui/reproduce/figure_seeds.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

// One architecture's values over its seeds.
struct Arch {
  std::string label;
  std::vector<double> intact, loss, head_drop;
  int head_most_important = 0;
};

const Arch* find(const std::vector<Arch>& archs, const std::string& label) {
  for (const auto& a : archs)
    if (a.label == label) return &a;
  return nullptr;
}

}  // namespace

std::string fig4_over_seeds(const ReproduceOptions& o, RenderSession& gl, const std::vector<std::vector<TrainedRun>>& per_point) {
  const fs::path dir = o.out / "fig4";
  std::vector<LabelledPolicy> policies;
  for (const auto& runs : per_point)
    for (const auto& r : runs) policies.push_back({arch_label(r.params.spec()), r.params.crawler, r.best_policy().policy});
  const std::vector<Fig4Policy> an = fig4_data(policies, o.quick ? 3 : 5, o.seed, o.jobs);

  CsvWriter csv({"arch", "seed_index", "seed", "intact", "relative_one_failure", "most_important", "head_drop"});
  std::vector<Arch> archs;
  size_t j = 0;
  for (const auto& runs : per_point) {
    Arch a;
    a.label = arch_label(runs.front().params.spec());
    for (size_t k = 0; k < runs.size(); ++k, ++j) {
      const RobustnessReport& rb = an[j].robust;
      csv.row(a.label, k, runs[k].params.seed, rb.intact.mean, rb.relative_one_failure, rb.most_important, rb.head_drop);
      a.intact.push_back(rb.intact.mean);
      a.loss.push_back(1 - rb.relative_one_failure);
      a.head_drop.push_back(rb.head_drop);
      a.head_most_important += rb.most_important == runs[k].params.crawler.suckers - 1;
    }
    archs.push_back(std::move(a));
  }
  write_file_atomic(dir / "fig4_seeds.csv", csv.text());

  std::vector<std::string> labels;
  std::vector<render::Strip> rel, head;
  for (const auto& a : archs) {
    labels.push_back(a.label);
    std::vector<double> r;
    for (double l : a.loss) r.push_back(1 - l);
    rel.push_back(strip_of(r));
    head.push_back(strip_of(a.head_drop));
  }
  auto strips = [&](const std::string& title, const std::string& y, const std::vector<render::Strip>& s) {
    const render::LinePlot p = render::category_strips(title, y, labels, s);
    return figure_image(o, gl, p, 1000, 560);
  };
  render::write_png(dir / "fig4b_one_failure_seeds.png",
                    strips("Fig. 4b over seeds: speed with one random failing sucker / intact", "relative speed", rel));
  render::write_png(dir / "fig4d_head_drop_seeds.png",
                    strips("Fig. 4d over seeds: speed drop when the head fails", "1 - v(head fails) / v(intact)", head));

  std::ostringstream r;
  r << "### Over seeds\n\n"
    << "The best policy of every seed's run, analysed as above. Median [interquartile range]; every seed in "
       "`fig4_seeds.csv`.\n\n"
    << "![one failure over seeds](fig4b_one_failure_seeds.png)\n![head drop over seeds](fig4d_head_drop_seeds.png)\n\n"
    << "| architecture | seeds | vbar intact | one failure / intact | head drop | head the most important |\n"
    << "|---|---|---|---|---|---|\n";
  for (const auto& a : archs) {
    std::vector<double> rel1;
    for (double l : a.loss) rel1.push_back(1 - l);
    r << "| " << a.label << " | " << a.intact.size() << " | " << median_iqr(a.intact, "%.5f") << " | "
      << median_iqr(rel1, "%.3f") << " | " << median_iqr(a.head_drop, "%.2f") << " | " << a.head_most_important << " of "
      << a.intact.size() << " |\n";
  }
  r << "\n| claim of the paper | holds in | the quantity [95% interval of its mean] |\n|---|---|---|\n";
  std::uint64_t stream = 0;
  auto interval = [&](const Spread& s) {
    return format_num("%.3f", s.mean) + " [" + format_num("%.3f", s.ci_low) + ", " + format_num("%.3f", s.ci_high) + "]";
  };
  for (const char* c : {"cc K=2", "cc-hive K=2", "central"}) {
    const Arch* a = find(archs, c);
    if (!a) continue;
    int holds = 0;
    for (double l : a->loss) holds += l < 0.10;
    r << "| one random failure costs " << c << " under 10% | " << holds << " of " << a->loss.size() << " | loss "
      << interval(spread_of(a->loss, derive_seed(o.seed ^ 0xF164u, stream++))) << " |\n";
  }
  for (const char* d : {"distributed", "hive"})
    for (const char* c : {"cc K=2", "central"}) {
      const Arch* a = find(archs, d);
      const Arch* b = find(archs, c);
      if (!a || !b) continue;
      const Paired p = paired_by_seed(a->loss, b->loss, derive_seed(o.seed ^ 0xF164u, stream++));
      r << "| one failure costs " << d << " more than " << c << " (paired by seed) | " << p.holds << " of " << p.n
        << " | loss difference " << interval(p.diff) << " |\n";
    }
  for (const auto& a : archs)
    r << "| the head is " << a.label << "'s most important sucker | " << a.head_most_important << " of " << a.intact.size()
      << " | |\n";
  if (const Arch* d = find(archs, "distributed")) {
    int holds = 0;
    for (double h : d->head_drop) holds += h > 0.4;
    r << "| the head's failure costs distributed about 60% (here: over 40%) | " << holds << " of " << d->head_drop.size()
      << " | head drop " << interval(spread_of(d->head_drop, derive_seed(o.seed ^ 0xF164u, stream++))) << " |\n";
  }
  if (const Arch* c = find(archs, "cc K=2")) {
    int holds = 0;
    for (double h : c->head_drop) holds += h < 0.20;
    r << "| the head's failure costs cc K=2 under 20% | " << holds << " of " << c->head_drop.size() << " | head drop "
      << interval(spread_of(c->head_drop, derive_seed(o.seed ^ 0xF164u, stream++))) << " |\n";
    if (const Arch* d = find(archs, "distributed")) {
      const Paired p = paired_by_seed(d->head_drop, c->head_drop, derive_seed(o.seed ^ 0xF164u, stream++));
      r << "| the head matters more to distributed than to cc K=2 (paired) | " << p.holds << " of " << p.n
        << " | head drop difference " << interval(p.diff) << " |\n";
    }
  }
  r << "\n";
  return r.str();
}

}  // namespace crawlerlab::cli
