// `crawlerlab reproduce FIGURE`: re-makes a figure of the paper into OUT/<figure>/ (data, plots,
// report.md). Figures are added here as their analyses land.
#include <map>
#include <memory>
#include <thread>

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

const std::map<std::string, FigureFn>& figures() {
  static const std::map<std::string, FigureFn> f = {{"appendix", reproduce_appendix}};
  return f;
}

int run_reproduce(const ReproduceArgs& a) {
  std::string names;
  for (auto& [name, fn] : figures()) names += (names.empty() ? "" : ", ") + name;
  const bool all = a.figure == "all";
  if (!all && !figures().count(a.figure))
    throw UsageError("FIGURE: '" + a.figure + "' is not available (available: " + names + ", all)");
  if (a.jobs < 0) throw UsageError("--jobs: must be >= 1 (0 = the number of cores)");
  ReproduceOptions o;
  o.out = a.out;
  o.quick = a.quick;
  o.seed = a.seed;
  o.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  make_output_dir(o.out);
  RenderSession gl;
  for (auto& [name, fn] : figures())
    if (all || name == a.figure) fn(o, gl);
  std::printf("wrote %s\n", o.out.string().c_str());
  return kExitOk;
}

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* sub = app.add_subcommand("reproduce", "Re-make a figure of the paper: data, plots and report.md");
  sub->add_option("figure", a->figure, "Figure to re-make (appendix, all)")->required();
  sub->add_option("--out,-o", a->out, "Output folder (one subfolder per figure)")->required();
  sub->add_flag("--quick", a->quick, "Reduced version (fewer points and seeds) that finishes in minutes");
  sub->add_option("--jobs,-j", a->jobs, "Worker threads for independent runs (default: the core count)");
  sub->add_option("--seed", a->seed, "Base seed; each run derives its own")->capture_default_str();
  sub->callback([a, &action] { action = [a] { return run_reproduce(*a); }; });
}

}  // namespace crawlerlab::cli
