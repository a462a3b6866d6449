// The model of the interactive lab, with no ImGui and no GL in it: what is selected (crawler,
// dynamics, controller), the crawler being shown and its recent history, playback, the user's
// interventions on suckers, and the live training run. The panel (lab_panel.h) edits a LabState;
// the window (lab_app.h) draws it; tests drive it directly or through the panel.
//
// One display step is a Rollout step (learning/rollout.h): (controller, crawler) => adhesion =>
// failures (random f, suckers marked failing) => forced adhere/release => crawler.step => history.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/recorder.h"
#include "learning/architecture.h"
#include "learning/greedy_policy.h"
#include "learning/rollout.h"
#include "ui/lab/trainer_thread.h"

namespace crawlerlab::lab {

// The dynamics the lab offers (docs/model.md, "Overdamped dynamics" and "Variants").
enum class DynamicsKind : int { overdamped = 0, damped = 1, periodic = 2, finite_adhesion = 3 };
// Display names, in enum order.
const std::vector<const char*>& dynamics_names();

// Where the actions come from.
enum class ControllerKind : int { fixed = 0, file = 1, train = 2 };

// What the crawler on screen plays while a run trains: the current greedy policy (what has been
// learned; the default) or that policy with the current epsilon of random actions (what the
// learner does, ExploringController).
enum class ShownPolicy : int { greedy = 0, exploring = 1 };

// What the user forces on one sucker.
enum class SuckerOverride : std::uint8_t { none = 0, adhere = 1, release = 2, fail = 3 };
// Display name: "none", "adhere", "release", "fail".
const char* override_name(SuckerOverride o);

// Everything the setup part of the panel selects; apply() turns it into a crawler and a controller.
struct LabSettings {
  int suckers = 12;                       // Ns
  int wavelength = 0;                     // N; 0 means N = Ns
  DynamicsKind dynamics = DynamicsKind::overdamped;
  double mass = 1.0;                      // damped
  double adhesion_eps = 1.0;              // finite adhesion
  ControllerKind controller = ControllerKind::fixed;
  std::string fixed_policy = "reference-hive";
  std::string policy_path;                // policy file or run folder
  ArchKind arch = ArchKind::hive;         // to train live
  int centers = 2;                        // K, for cc and cc-hive
  long long steps_per_episode = 0;        // 0: the architecture's default (docs/model.md, "Training protocol")
  std::uint64_t seed = 1;
};

// The crawler parameters the settings describe (the defaults of docs/model.md, "Constants and their fields", for everything else).
CrawlerParams crawler_params(const LabSettings& s);
// The training parameters for the settings' architecture, resolved (not yet validated).
TrainParams train_params(const LabSettings& s);

class LabState {
 public:
  // Steps of history kept for the trail, the strip and the kymograph export.
  static constexpr int kHistorySteps = 3000;
  // Steps over which recent_speed() measures.
  static constexpr int kSpeedWindow = 600;
  // The episode rate training starts with: a few a second, so that a class sees the greedy
  // policy settle between changes (the panel's "fastest" lifts the limit).
  static constexpr double kClassEpisodeRate = 3;
  // Where training has no thread (workers.h): the part of each frame it gets, in seconds.
  static constexpr double kTrainSliceSeconds = 0.010;

  // A lab showing the settings `s` (throws std::invalid_argument when they cannot be applied).
  explicit LabState(const LabSettings& s = {});
  ~LabState();

  // ---- Setup
  // Rebuilds the crawler and the controller from `s` and stops any training run; returns an
  // empty string, or a message (and changes nothing) when `s` cannot be applied.
  std::string apply(const LabSettings& s);
  const LabSettings& settings() const { return settings_; }

  // ---- Playback
  bool playing() const { return playing_; }
  void set_playing(bool on) { playing_ = on; }
  void toggle_playing() { playing_ = !playing_; }
  int steps_per_frame() const { return steps_per_frame_; }
  // The most steps a frame may advance: beyond it a frame takes longer than a frame's time.
  static constexpr int kMaxStepsPerFrame = 2000;
  // Sets the steps advanced per rendered frame while playing (clamped to 1..kMaxStepsPerFrame:
  // the slider's range; the command line refuses values outside it).
  void set_steps_per_frame(int n);
  // Advances the crawler by one display step.
  void step();
  // Once per rendered frame: gives training its slice where it has no thread, takes the
  // trainer's latest snapshot, then advances
  // steps_per_frame() steps when playing.
  void frame();
  // Restarts the crawler (initial condition, then the equilibration steps), clears history,
  // interventions and failures.
  void reset();

  // ---- Intervention
  // Forces sucker i to adhere, to release, to fail (random actions), or gives it back to the controller.
  void set_override(int i, SuckerOverride o);
  SuckerOverride override_of(int i) const { return overrides_[static_cast<size_t>(i)]; }
  // Number of suckers with each override other than none.
  int override_count(SuckerOverride o) const;
  // Gives every sucker back to the controller.
  void clear_overrides();
  // Makes `f` random suckers fail, drawn anew every step (0..Ns).
  void set_random_failures(int f);
  int random_failures() const { return random_failures_; }

  // ---- Training (controller == train)
  // Starts a new training run of the settings' architecture; returns "" or why not.
  std::string start_training();
  void pause_training();
  void resume_training();
  // Stops and forgets the run (its curve and policy stay shown until the next start).
  void stop_training();
  bool training() const { return trainer_ != nullptr && !snapshot_.finished; }
  bool training_paused() const { return trainer_ != nullptr && trainer_->paused(); }
  // Limits the run to this many episodes per second (0: unlimited).
  void set_episode_rate_limit(double per_second);
  double episode_rate_limit() const { return rate_limit_; }
  // Which policy the crawler on screen plays while training (from the next frame on).
  void set_shown_policy(ShownPolicy s);
  // Which policy the crawler on screen plays while training (greedy by default).
  ShownPolicy shown_policy() const { return shown_; }
  // The trainer's snapshot as of the last frame().
  const TrainSnapshot& train_snapshot() const { return snapshot_; }
  // Blocks until the run has `episodes` episodes (for tests); returns false on timeout.
  bool wait_for_episodes(int episodes, double timeout_s) const;
  // Blocks until the run's speed curve has `points` points (for tests); false on timeout.
  bool wait_for_speed_points(int points, double timeout_s) const;

  // ---- Read-outs
  const Crawler& crawler() const { return rollout_->crawler(); }
  // The recent history (between kHistorySteps and twice that many steps, once played so long).
  const Recorder& history() const;
  // Failing suckers of the last step (random and marked), 1 = failing.
  std::span<const std::uint8_t> failing() const { return rollout_->failing(); }
  // vbar over the last kSpeedWindow steps (fewer at the start); 0 before two steps.
  double recent_speed() const;
  // Steps recent_speed() measured over (kSpeedWindow, fewer at the start).
  int recent_speed_steps() const;
  // Steps since the last reset (after equilibration).
  long long steps_since_reset() const { return steps_since_reset_; }
  // Name of the controller playing, e.g. "reference-hive" or "hive (training, episode 12)".
  std::string controller_name() const;
  // The learned policy being played, if the controller is one (file or live training; while
  // exploring, the greedy policy under the random actions).
  const GreedyPolicy* played_policy() const;
  // The last message for the status line (errors of apply(), load and save results, ...).
  const std::string& status() const { return status_; }
  void set_status(std::string s) { status_ = std::move(s); }

 private:
  // Hands the overrides and random failures to the rollout (failures start afresh).
  void push_overrides();
  void take_snapshot();
  // Makes the crawler on screen play the snapshot's policy as shown_ says, if it does not yet.
  void play_snapshot_policy();

  LabSettings settings_;
  std::unique_ptr<Rollout> rollout_;  // the crawler on screen, its controller and failures
  // The policy of a loaded policy file: hive files play as a LocalPolicy, which is not a
  // GreedyController, and must still be savable.
  std::optional<GreedyPolicy> file_policy_;
  Recorder history_a_, history_b_;  // staggered: cleared at 2 kHistorySteps, kHistorySteps apart
  bool playing_ = false;
  int steps_per_frame_ = 10;
  long long steps_since_reset_ = 0;
  std::vector<SuckerOverride> overrides_;
  int random_failures_ = 0;
  std::unique_ptr<TrainerThread> trainer_;
  TrainSnapshot snapshot_;
  double rate_limit_ = kClassEpisodeRate;
  ShownPolicy shown_ = ShownPolicy::greedy;
  std::string status_;
};

}  // namespace crawlerlab::lab
