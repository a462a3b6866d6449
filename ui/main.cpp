// crawlerlab: the command-line entry point. It parses, dispatches to one command and maps
// errors to the exit codes of ui/cli.h; the commands live in cmd_*.cpp. Built without the renderer
// (CRAWLERLAB_BUILD_RENDER=OFF), the commands that draw are still listed but only say so.
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/crawler.h"
#include "io/atomic_file.h"
#include "ui/cli.h"

namespace {
#ifndef CRAWLERLAB_WITH_RENDER
// Registers `name` as a command that accepts anything and fails (exit 1): this build has no renderer.
void add_unavailable_command(CLI::App& app, crawlerlab::cli::Action& action, const std::string& name) {
  auto* sub = app.add_subcommand(name, "(not in this build: configured with CRAWLERLAB_BUILD_RENDER=OFF)");
  sub->prefix_command();  // takes whatever follows, so any arguments get the same message
  sub->callback([name, &action] {
    action = [name] {
      std::fprintf(stderr, "crawlerlab: %s: built without the renderer (configure with -DCRAWLERLAB_BUILD_RENDER=ON)\n",
                   name.c_str());
      return crawlerlab::cli::kExitFailure;
    };
  });
}
#endif

// The option called `name` in `app` or a subcommand it parsed, or nullptr.
const CLI::Option* parsed_option(const CLI::App& app, const std::string& name) {
  if (const CLI::Option* o = app.get_option_no_throw(name)) return o;
  for (const CLI::App* sub : app.get_subcommands())
    if (const CLI::Option* o = parsed_option(*sub, name)) return o;
  return nullptr;
}

// CLI11's message for a parse error; one for a value that does not convert to its option's
// type ("Could not convert: --fps = x") in the form of the options parsed by hand: "--fps:
// expected an integer, got 'x'".
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& e) {
  const std::string what = e.what(), lead = "Could not convert: ";
  const size_t eq = what.find(" = ");
  if (what.rfind(lead, 0) != 0 || eq == std::string::npos) return what;
  const std::string name = what.substr(lead.size(), eq - lead.size()), value = what.substr(eq + 3);
  const CLI::Option* o = parsed_option(app, name);
  if (!o) return what;
  const std::string type = o->get_type_name().substr(0, o->get_type_name().find(':'));
  const char* expected = type == "INT" ? "an integer" : type == "UINT" ? "an integer >= 0" : type == "FLOAT" ? "a number" : nullptr;
  if (!expected) return what;
  // An integer too large for its option's type fails to convert too.
  const bool integer = !value.empty() && value.find_first_not_of("0123456789", value[0] == '-' ? 1 : 0) == std::string::npos &&
                       value != "-";
  if (integer && type != "FLOAT" && !(type == "UINT" && value[0] == '-')) return name + ": out of range, got '" + value + "'";
  return name + ": expected " + expected + ", got '" + value + "'";
}
}  // namespace

int main(int argc, char** argv) {
  using namespace crawlerlab::cli;
  // Ctrl-C, kill or a crash while a file is being written removes its temporary.
  crawlerlab::remove_temporaries_on_signals();
  CLI::App app{"CrawlerLab: a lab for crawlers that learn to move (suckers, springs, a CPG wave, Q-learning)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "crawlerlab 0.1.0");
  Action action;
  add_simulate_command(app, action);
  add_train_command(app, action);
  add_eval_command(app, action);
  add_sweep_command(app, action);
  add_bench_command(app, action);
#ifdef CRAWLERLAB_WITH_RENDER
  add_video_command(app, action);
  add_kymograph_command(app, action);
  add_strip_command(app, action);
  add_ui_command(app, action);
  add_reproduce_command(app, action);
#else
  for (const char* name : {"video", "kymograph", "strip", "ui", "reproduce"}) add_unavailable_command(app, action, name);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "crawlerlab: %s\n", parse_error_message(app, e).c_str());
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
