// crawlerlab: the command-line entry point. It parses, dispatches to one command and maps
// errors to DESIGN.md's exit codes; the commands live in cmd_*.cpp.
#include <cstdio>
#include <iostream>

#include "engine/crawler.h"
#include "io/atomic_file.h"
#include "ui/cli.h"

int main(int argc, char** argv) {
  using namespace crawlerlab::cli;
  CLI::App app{"CrawlerLab: a lab for crawlers that learn to move (suckers, springs, a CPG wave, Q-learning)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "crawlerlab 0.1.0");
  Action action;
  add_simulate_command(app, action);
  add_train_command(app, action);
  add_eval_command(app, action);
  add_bench_command(app, action);
  add_video_command(app, action);
  add_kymograph_command(app, action);
  add_strip_command(app, action);
  add_ui_command(app, action);
  add_reproduce_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "crawlerlab: %s\n", e.what());
    return kExitUsage;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "crawlerlab: %s\n", e.what());
    return kExitUsage;
  }
  try {
    return action ? action() : kExitUsage;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "crawlerlab: %s\n", e.what());
    return kExitUsage;
  } catch (const crawlerlab::NumericalInstability& e) {
    std::fprintf(stderr, "crawlerlab: %s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crawlerlab: error: %s\n", e.what());
    return kExitFailure;
  }
}
