// `crawlerlab reproduce FIGURE`: re-makes a figure of the paper into OUT/<figure>/ (data, plots,
// report.md); `all` makes every figure and joins their reports into OUT/report.md.
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "io/csv.h"
#include "io/atomic_file.h"

#include "ui/cli.h"
#include "ui/reproduce/reproduce.h"

namespace crawlerlab::cli {

namespace {

struct ReproduceArgs {
  std::string figure;
  std::string out;
  bool quick = false;
  int jobs = 0;
  std::uint64_t seed = 1;
};

using FigureFn = void (*)(const ReproduceOptions&, RenderSession&);

// In the order `all` makes them: fig3 trains every run the later figures read back.
const std::vector<std::pair<std::string, FigureFn>>& figures() {
  static const std::vector<std::pair<std::string, FigureFn>> f = {
      {"fig3", reproduce_fig3}, {"fig2", reproduce_fig2}, {"fig4", reproduce_fig4},
      {"fig5", reproduce_fig5}, {"fig6", reproduce_fig6}, {"appendix", reproduce_appendix}};
  return f;
}

int run_reproduce(const ReproduceArgs& a) {
  std::string names;
  for (auto& [name, fn] : figures()) names += (names.empty() ? "" : ", ") + name;
  const bool all = a.figure == "all";
  bool known = false;
  for (auto& [name, fn] : figures()) known |= name == a.figure;
  if (!all && !known)
    throw UsageError("FIGURE: '" + a.figure + "' is not available (available: " + names + ", all)");
  if (a.jobs < 0) throw UsageError("--jobs: must be >= 1 (0 = the number of cores)");
  ReproduceOptions o;
  o.out = a.out;
  o.quick = a.quick;
  o.seed = a.seed;
  o.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  check_output_dir(o.out);
  RenderSession gl;
  std::string report = "# Reproduction of \"Learning to crawl\"" + std::string(o.quick ? " (quick run)" : "") + "\n\n";
  CsvWriter timings({"figure", "seconds"});
  for (auto& [name, fn] : figures()) {
    if (!all && name != a.figure) continue;
    const auto t0 = std::chrono::steady_clock::now();
    fn(o, gl);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* sub = app.add_subcommand("reproduce", "Re-make a figure of the paper: data, plots and report.md");
  sub->add_option("figure", a->figure, "Figure to re-make (fig2, fig3, fig4, fig5, fig6, appendix, all)")->required();
  sub->add_option("--out,-o", a->out, "Output folder (one subfolder per figure)")->required();
  sub->add_flag("--quick", a->quick, "Reduced version (fewer points and seeds) that finishes in minutes");
  sub->add_option("--jobs,-j", a->jobs, "Worker threads for independent runs (default: the core count)");
  sub->add_option("--seed", a->seed, "Base seed; each run derives its own")->check(CLI::NonNegativeNumber)->capture_default_str();
  sub->callback([a, &action] { action = [a] { return run_reproduce(*a); }; });
}

}  // namespace crawlerlab::cli
