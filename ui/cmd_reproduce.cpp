// `crawlerlab reproduce FIGURE`: re-makes a figure of the paper into OUT/<figure>/ (data, plots,
// report.md); `all` makes every figure and joins their reports into OUT/report.md. First every
// run the figures read is trained as a sweep into OUT/runs (ui/reproduce/plan.h): here with
// --jobs processes, over MPI ranks under mpirun, or one --shard I/N of a job array, after which
// `--merge` makes the figures from the runs every shard trained.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "io/clock.h"

#include "store/sweep.h"
#include "ui/cli.h"
#include "playback/video_spec.h"
#include "engine/crawler_lanes.h"
#include "ui/field_options.h"
#include "ui/picture_options.h"
#include "ui/reproduce/plan.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"
#include "ui/sweep_runner.h"

namespace crawlerlab::cli {

namespace {

// More seeds than any ensemble needs: a typo (--seeds 1000000) is refused, not trained.
constexpr int kMaxSeeds = 1000;
// The smallest --size: a plot's title, axes and labels need this room.
constexpr int kMinFigureWidth = 320, kMinFigureHeight = 180;

struct ReproduceArgs {
  std::string figure;
  std::string out;
  std::string shard;
  bool quick = false, merge = false, jobs_given = false;
  bool seeds_rest_given = false, seeds_big_given = false, max_table_gb_given = false;
  int jobs = 0, seeds = 1, seeds_rest = -1, seeds_big = -1;  // -1: as many as the tier above
  int lanes = CrawlerLanes::kLanes;
  bool lanes_given = false;
  std::uint64_t seed = 1;
  double max_table_gb = 0;  // 0: reproduce_memory_gb()
  std::string size;         // every plot's WxH; empty: each figure's own
  double font_scale = 1;
};

using FigureFn = void (*)(const ReproduceOptions&, RenderSession&);

// In the order `all` makes them: fig3 trains every run the later figures read back.
const std::vector<std::pair<std::string, FigureFn>>& figures() {
  static const std::vector<std::pair<std::string, FigureFn>> f = {
      {"fig3", reproduce_fig3}, {"fig2", reproduce_fig2}, {"fig4", reproduce_fig4},
      {"fig5", reproduce_fig5}, {"fig6", reproduce_fig6}, {"appendix", reproduce_appendix}};
  return f;
}

// Makes the figures `chosen` from the trained runs in o.out/runs.
int make_figures(const ReproduceOptions& o, const std::vector<std::string>& chosen, bool all) {
  RenderSession gl;
  std::string report = "# Reproduction of \"Learning to crawl\"" + std::string(o.quick ? " (quick run)" : "") + "\n\n";
  CsvWriter timings({"figure", "seconds"});
  for (auto& [name, fn] : figures()) {
    if (std::find(chosen.begin(), chosen.end(), name) == chosen.end()) continue;
    const double t0 = now_seconds();
    fn(o, gl);
    const double s = now_seconds() - t0;
    std::fprintf(stderr, "%s: %.1f s\n", name.c_str(), s);
    timings.row(name, s);
    // Image links stay valid from OUT/: prefix them with the figure's folder.
    std::string section = read_file(o.out / name / "report.md"), fixed;
    for (size_t i = 0; i < section.size(); ++i) {
      fixed += section[i];
      if (section[i] == '(' && i > 0 && section[i - 1] == ']') fixed += name + "/";
    }
    report += fixed;
  }
  if (all) {
    write_report(o.out, report);
    write_file_atomic(o.out / "timings.csv", timings.text());
  }
  std::printf("wrote %s\n", o.out.string().c_str());
  return kExitOk;
}

// The training stage on this process (and, with `mpi`, on every rank), then the figures on
// the root rank unless this is one shard of several.
int reproduce_ranks(const ReproduceArgs& a, const ReproduceOptions& o, const std::vector<std::string>& chosen,
                    const SweepGrid& g, const std::vector<int>& mine, Mpi* mpi, bool root) {
  const std::string again = "crawlerlab reproduce " + a.figure + " --out " + o.out.string() + (o.quick ? " --quick" : "") +
                            (o.seed != 1 ? " --seed " + std::to_string(o.seed) : "") +
                            (o.seeds != 1 ? " --seeds " + std::to_string(o.seeds) : "") +
                            (a.seeds_rest > 0 ? " --seeds-rest " + std::to_string(a.seeds_rest) : "") +
                            (a.seeds_big > 0 ? " --seeds-big " + std::to_string(a.seeds_big) : "") +
                            (a.max_table_gb > 0 ? " --max-table-gb " + format_num("%g", a.max_table_gb) : "") +
                            (a.size.empty() ? "" : " --size " + a.size) +
                            (a.font_scale != 1 ? " --font-scale " + format_num("%g", a.font_scale) : "");
  if (!a.merge) {
    if (root) make_sweep_folders(o.out, FolderKind::reproduce, "--out");
#ifdef CRAWLERLAB_WITH_MPI
    if (mpi) mpi->barrier();  // the folders exist before any rank trains
#endif
    const SweepTraining t = train_sweep_runs(o.out, g, mine, o.jobs, mpi, root, false, a.lanes);
    if (!t.completed) return t.stopped_exit_code();
    if (!root) return kExitOk;     // rank 0 alone makes the figures
  }
  const SweepCounts c = count_sweep(o.out, g);
  // Runs whose tables outgrew this machine's memory are points Fig. 3 skips, saying so.
  if (c.failed_memory > 0)
    std::fprintf(stderr, "reproduce: %d run(s) not trained: their Q tables outgrew --max-table-gb %g (why: %s/<run>.json)\n",
                 c.failed_memory, o.max_table_gb, (o.out / "status").c_str());
  if (c.failed > c.failed_memory) {
    std::fprintf(stderr, "crawlerlab: reproduce: %d of %d runs failed (why: %s/<run>.json); no figure made\n",
                 c.failed - c.failed_memory, c.total, (o.out / "status").c_str());
    return kExitFailure;
  }
  if (c.missing > 0) {
    if (!a.shard.empty()) {
      std::fprintf(stderr, "reproduce: shard %s done; %d of %d runs are other shards' (once every shard is done: %s --merge)\n",
                   a.shard.c_str(), c.missing, c.total, again.c_str());
      return kExitOk;
    }
    std::fprintf(stderr, "crawlerlab: reproduce --merge: %d of %d runs are not trained yet (run every shard first: %s --shard I/N); "
                 "no figure made\n", c.missing, c.total, again.c_str());
    return kExitFailure;
  }
  return make_figures(o, chosen, a.figure == "all");
}

int run_reproduce(const ReproduceArgs& a) {
  std::string names;
  for (auto& [name, fn] : figures()) names += (names.empty() ? "" : ", ") + name;
  const bool all = a.figure == "all";
  bool known = false;
  for (auto& [name, fn] : figures()) known |= name == a.figure;
  if (!all && !known)
    throw UsageError("FIGURE: '" + a.figure + "' is not available (available: " + names + ", all)");
  if (a.jobs < 0 || a.jobs > kMaxJobs)
    throw UsageError("--jobs: must be in 1.." + std::to_string(kMaxJobs) + " (0 = the number of cores)");
  if (a.seeds < 1 || a.seeds > kMaxSeeds)
    throw UsageError("--seeds: must be in 1.." + std::to_string(kMaxSeeds) + " (got " + std::to_string(a.seeds) + ")");
  if (a.merge && !a.shard.empty()) throw UsageError("--merge: not with --shard (merge once every shard is done)");
  if (a.merge && a.jobs_given) throw UsageError("--jobs: not with --merge (it trains nothing)");
  check_lanes_option(a.lanes);
  if (a.merge && a.lanes_given) throw UsageError("--lanes: not with --merge (it trains nothing)");
  const std::pair<int, int> shard = a.shard.empty() ? std::pair<int, int>{0, 1} : parse_shard(a.shard);
  ReproduceOptions o;
  o.out = a.out;
  o.quick = a.quick;
  o.seed = a.seed;
  o.seeds = a.seeds;
  for (auto [value, name, given] : {std::tuple{a.seeds_rest, "--seeds-rest", a.seeds_rest_given},
                                    std::tuple{a.seeds_big, "--seeds-big", a.seeds_big_given}})
    if (given && (value < 1 || value > a.seeds))
      throw UsageError(std::string(name) + ": must be in 1..--seeds (" + std::to_string(a.seeds) + "), got " +
                       std::to_string(value));
  o.seeds_rest = a.seeds_rest > 0 ? a.seeds_rest : o.seeds;
  o.seeds_big = a.seeds_big > 0 ? a.seeds_big : o.seeds_rest;
  if (a.max_table_gb_given && !(a.max_table_gb > 0 && std::isfinite(a.max_table_gb)))
    throw UsageError("--max-table-gb: must be a finite number > 0 (got " + format_num("%g", a.max_table_gb) + ")");
  o.max_table_gb = a.max_table_gb > 0 ? a.max_table_gb : reproduce_memory_gb();
  if (!a.size.empty()) {
    parse_size(a.size, "--size", o.width, o.height);
    // Smaller plots have no room for their axes' labels.
    if (o.width < kMinFigureWidth || o.height < kMinFigureHeight)
      throw UsageError("--size: plots must be at least " + std::to_string(kMinFigureWidth) + "x" +
                       std::to_string(kMinFigureHeight) + " (got " + a.size + ")");
  }
  check_font_scale_option(a.font_scale);
  o.font_scale = a.font_scale;
  o.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  check_output_dir(o.out);
  std::vector<std::string> chosen;
  for (auto& [name, fn] : figures())
    if (all || name == a.figure) chosen.push_back(name);
  // Every run is resolved and validated before anything is written.
  const SweepGrid g = reproduce_grid(chosen, o);
  // A folder of another kind, or runs of another configuration (a --quick folder given to a full
  // reproduce), are refused before anything is written.
  check_sweep_folder(o.out, g, FolderKind::reproduce, "--out");
  const std::vector<int> mine = shard_runs(g, shard.first, shard.second);
  const std::unique_ptr<Mpi> mpi = a.merge ? nullptr : start_mpi_if_launched(a.jobs_given, "reproduce");
  const bool root = !mpi || mpi->rank() == 0;
  // One rank failing alone (e.g. rank 0 cannot write --out) ends all of them.
  return on_this_rank(mpi.get(), [&] { return reproduce_ranks(a, o, chosen, g, mine, mpi.get(), root); });
}

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* sub = app.add_subcommand("reproduce", "Re-make a figure of the paper: data, plots and report.md");
  sub->add_option("figure", a->figure, "Figure to re-make (fig2, fig3, fig4, fig5, fig6, appendix, all)")->required();
  sub->add_option("--out,-o", a->out, "Output folder (one subfolder per figure)")->required()->check(non_empty_path());
  sub->add_flag("--quick", a->quick, "Reduced version (fewer points and seeds) that finishes in minutes");
  sub->add_option_function<int>("--jobs,-j", [a](int j) { a->jobs = j; a->jobs_given = true; },
                                "Runs trained at once, and threads for evaluations (default: the core count) [1.." +
                                    std::to_string(kMaxJobs) + "]");
  sub->add_option("--shard", a->shard, "Train only shard I of N (0-based) of the runs, e.g. $SLURM_ARRAY_TASK_ID/N; no figure")
      ->type_name("I/N");
  add_lanes_option(sub, a->lanes, a->lanes_given);
  sub->add_flag("--merge", a->merge, "Make the figures from the runs the shards trained (trains nothing)");
  sub->add_option("--seed", a->seed, "Base seed; each run derives its own [0..2^64-1]")
      ->check(seed_text())
      ->capture_default_str();
  sub->add_option("--seeds", a->seeds,
                  "Independent trainings of each Fig. 3 point that the paper's claims compare (hive, distributed, "
                  "cc K=2, central at Ns <= 12; distributed at 15): medians, IQR and bootstrap intervals over them, "
                  "in Figs. 3, 4 and 5 [1.." + std::to_string(kMaxSeeds) + "]")
      ->capture_default_str();
  sub->add_option_function<int>("--seeds-rest", [a](int n) { a->seeds_rest = n; a->seeds_rest_given = true; },
                                "Seeds of the other Fig. 3 points (default: --seeds) [1..--seeds]");
  sub->add_option_function<int>("--seeds-big", [a](int n) { a->seeds_big = n; a->seeds_big_given = true; },
                                "Seeds of the largest tables: central beyond Ns = 12, centres of 15 suckers (default: "
                                "--seeds-rest) [1..--seeds]");
  sub->add_option_function<double>("--max-table-gb", [a](double gb) { a->max_table_gb = gb; a->max_table_gb_given = true; },
                  "Memory each run's Q tables may hold, in GB (default: 8, or half of this machine's memory when "
                  "less); a Fig. 3 point whose tables outgrow it is skipped, and the report says so")
      ->type_name("GB");
  sub->add_option("--size", a->size,
                  "Every plot's size WIDTHxHEIGHT (default: each figure's own, about 1000x560); text, lines and "
                  "margins scale with the height (720: the reference), kymographs' rows with it")
      ->type_name("WxH");
  add_font_scale_option(sub, a->font_scale);
  sub->callback([a, &action] { action = [a] { return run_reproduce(*a); }; });
}

}  // namespace crawlerlab::cli
