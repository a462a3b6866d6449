// `crawlerlab ui`: the interactive lab (Dear ImGui), in a window or headless for screenshots.
// It parses, sets up a LabState as the options say, and runs the lab's frame loop.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "learning/fixed_policies.h"
#include "render/window_context.h"
#include "ui/cli.h"
#include "ui/field_options.h"
#include "ui/lab/lab_app.h"
#include "ui/lab/lab_state.h"
#include "ui/picture_options.h"
#include "ui/playback_options.h"
#include "playback/video_spec.h"

namespace crawlerlab::cli {

namespace {

// Bounds of the options that count: frames of a run (an hour at 30 fps is 10^5), control
// centres (the crawler's largest), and steps per training episode (train's).
constexpr int kMaxFrames = 1000000, kMaxCenters = 4096;
constexpr long long kMaxStepsPerEpisode = 1000000000;

struct UiOptions {
  lab::LabRunOptions run;
  std::string size = "1280x820";
  int suckers = 12, wavelength = 0;
  double mass = 0, adhesion = std::numeric_limits<double>::infinity();
  bool periodic = false;
  std::string policy = "reference-hive";
  std::string train;
  int centers = 2;
  long long steps_per_episode = 0;
  double episode_rate = lab::LabState::kClassEpisodeRate;
  std::uint64_t seed = 1;
  bool play = false;
  int steps_per_frame = 10;
  int fail = 0;
  std::vector<int> fail_sucker;
  std::string out = "lab-out";
  double font_scale = 1;
  bool frames_given = false;
};

lab::LabSettings settings_of(const UiOptions& o) {
  // The crawler options mean what they mean everywhere (engine/params.cpp's checks).
  CrawlerParams probe;
  probe.suckers = o.suckers;
  probe.wavelength = o.wavelength;
  probe.mass = o.mass;
  probe.adhesion_eps = o.adhesion;
  probe.periodic = o.periodic;
  require_valid(validate(probe));
  lab::LabSettings s;
  s.suckers = o.suckers;
  s.wavelength = o.wavelength;
  s.seed = o.seed;
  if (o.periodic) s.dynamics = lab::DynamicsKind::periodic;
  if (o.mass > 0) s.dynamics = lab::DynamicsKind::damped, s.mass = o.mass;
  if (std::isfinite(o.adhesion)) s.dynamics = lab::DynamicsKind::finite_adhesion, s.adhesion_eps = o.adhesion;
  bool fixed = false;
  for (auto n : fixed_policy_names()) fixed = fixed || n == o.policy;
  if (fixed) {
    s.controller = lab::ControllerKind::fixed;
    s.fixed_policy = o.policy;
  } else {
    s.controller = lab::ControllerKind::file;
    s.policy_path = o.policy;
  }
  if (!o.train.empty()) {
    const auto arch = arch_from_name(o.train);
    if (!arch) throw UsageError("--train: unknown architecture '" + o.train + "'");
    s.controller = lab::ControllerKind::train;
    s.arch = *arch;
    s.centers = o.centers;
    s.steps_per_episode = o.steps_per_episode;
  }
  return s;
}

int run_ui(UiOptions o) {
  parse_size(o.size, "--size", o.run.width, o.run.height);
  if (o.run.width < 640 || o.run.height < 480)
    throw UsageError("--size: expected WxH of at least 640x480, got '" + o.size + "'");
  // Refused, never clamped: a value the lab cannot honour is a mistake the user should hear of.
  if (o.frames_given && (o.run.frames < 1 || o.run.frames > kMaxFrames))
    throw UsageError("--frames: must be in 1.." + std::to_string(kMaxFrames));
  if (!o.frames_given && (o.run.headless || !o.run.screenshot.empty())) o.run.frames = 60;
  if (o.steps_per_frame < 1 || o.steps_per_frame > lab::LabState::kMaxStepsPerFrame)
    throw UsageError("--steps-per-frame: must be in 1.." + std::to_string(lab::LabState::kMaxStepsPerFrame));
  if (o.fail < 0 || o.fail > o.suckers)
    throw UsageError("--fail: must be in 0.." + std::to_string(o.suckers) + " (the number of suckers)");
  if (!(o.episode_rate >= 0) || !std::isfinite(o.episode_rate)) throw UsageError("--episode-rate: must be >= 0 (0: no limit)");
  if (o.steps_per_episode < 0 || o.steps_per_episode > kMaxStepsPerEpisode)
    throw UsageError("--steps-per-episode: must be in 0.." + std::to_string(kMaxStepsPerEpisode) + " (0: the paper's)");
  check_font_scale_option(o.font_scale);
  o.run.font_scale = static_cast<float>(o.font_scale);
  if (o.centers < 1 || o.centers > kMaxCenters) throw UsageError("--centers: must be in 1.." + std::to_string(kMaxCenters));
  require_distinct(o.fail_sucker, "--fail-sucker");
  // Output places before any frame is drawn: a screenshot is written only after rendering.
  if (!o.run.screenshot.empty()) prepare_output_file(o.run.screenshot, "--screenshot", ".png");
  if (o.run.export_at_end || o.run.record) check_output_dir(o.out);
  if (!o.run.headless) {
    if (auto why = render::WindowContext::display_problem(); !why.empty())
      throw UsageError("ui: " + why + "; the lab needs a display (or use --headless for screenshots)");
  }
  lab::LabState state;
  if (auto err = state.apply(settings_of(o)); !err.empty()) throw UsageError("ui: " + err);
  state.set_steps_per_frame(o.steps_per_frame);
  state.set_episode_rate_limit(o.episode_rate);
  if (o.fail > 0) state.set_random_failures(o.fail);
  for (int i : o.fail_sucker) {
    if (i < 0 || i >= o.suckers) throw UsageError("--fail-sucker: " + std::to_string(i) + " is not a sucker of 0.." +
                                                  std::to_string(o.suckers - 1));
    state.set_override(i, lab::SuckerOverride::fail);
  }
  if (!o.train.empty()) {
    if (auto err = state.start_training(); !err.empty()) throw UsageError("--train: " + err);
  }
  state.set_playing(o.play);
  lab::LabUi ui;
  std::snprintf(ui.out_dir, sizeof ui.out_dir, "%s", o.out.c_str());
  if (state.settings().controller == lab::ControllerKind::file)
    std::snprintf(ui.policy_path, sizeof ui.policy_path, "%s", o.policy.c_str());
  return lab::run_lab(state, ui, o.run);
}

}  // namespace

void add_ui_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<UiOptions>();
  auto* cmd = app.add_subcommand("ui", "The interactive lab: crawler view, kymograph, live training (needs a display, or --headless).");
  cmd->add_option("--frames", o->run.frames,
                  "Quit after this many frames (default: when the window closes) [1.." + std::to_string(kMaxFrames) + "]");
  cmd->add_option("--screenshot", o->run.screenshot, "Write the last frame as a PNG (a .png file)")->check(non_empty_path());
  cmd->add_flag("--headless", o->run.headless, "Draw into an offscreen OSMesa frame instead of a window");
  cmd->add_option("--size", o->size, "Window size WxH (640x480 .. 8192x8192)")->capture_default_str();
  cmd->add_option("--suckers", o->suckers, "Ns [2..4096]")->capture_default_str();
  cmd->add_option("--wavelength", o->wavelength, "N, in suckers (0: N = Ns) [0..100000]");
  cmd->add_option("--mass", o->mass, "Damped dynamics with this mass");
  cmd->add_option("--adhesion", o->adhesion, "Finite adhesion eps > 0 (default inf: infinite adhesion)");
  cmd->add_flag("--periodic", o->periodic, "The periodic ring crawler");
  cmd->add_option("--policy", o->policy, "Fixed policy name or policy file / run folder")->capture_default_str();
  cmd->add_option("--train", o->train, "Train this architecture live: " + joined_arch_names("|", "|"));
  cmd->add_option("--centers", o->centers, "Control centres K for cc and cc-hive [1.." + std::to_string(kMaxCenters) + "]")
      ->capture_default_str();
  cmd->add_option("--steps-per-episode", o->steps_per_episode,
                  "Training steps per episode (0: the paper's) [0.." + std::to_string(kMaxStepsPerEpisode) + "]");
  cmd->add_option("--episode-rate", o->episode_rate, "At most this many training episodes per second (0: no limit)")
      ->capture_default_str();
  add_font_scale_option(cmd, o->font_scale);  // the lab's widgets grow with its text
  cmd->add_option("--seed", o->seed, "Seed of training and of random actions [0..2^64-1]")
      ->check(seed_text())
      ->capture_default_str();
  cmd->add_flag("--play", o->play, "Start playing at once");
  cmd->add_option("--steps-per-frame", o->steps_per_frame,
                  "Steps per frame while playing [1.." + std::to_string(lab::LabState::kMaxStepsPerFrame) + "]")
      ->capture_default_str();
  auto* fail = cmd->add_option("--fail", o->fail, "Random failing suckers, redrawn every step [0..--suckers]");
  cmd->add_option("--fail-sucker", o->fail_sucker, "Mark this sucker failing (repeatable, each once) [0..--suckers - 1]")
      ->excludes(fail);
  cmd->add_flag("--record", o->run.record, "Record every frame as an MP4 into --out");
  cmd->add_flag("--export", o->run.export_at_end, "On the last frame, export the view, the kymograph and a learned policy into --out");
  cmd->add_option("--out", o->out, "Folder for exports (PNG, MP4, policies)")->capture_default_str()->check(non_empty_path());
  cmd->callback([o, cmd, &action] {
    o->frames_given = cmd->count("--frames") > 0;
    action = [o] { return run_ui(*o); };
  });
}

}  // namespace crawlerlab::cli
