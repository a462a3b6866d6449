#include "ui/lab/lab_state.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "engine/speed.h"
#include "learning/fixed_policies.h"
#include "store/policy_arg.h"
#include "learning/exploring_controller.h"

namespace crawlerlab::lab {

namespace {
// Independent streams of the settings' seed: the display crawler's random actions and failures.
constexpr std::uint64_t kDisplayStream = 101;

}  // namespace

const std::vector<const char*>& dynamics_names() {
  static const std::vector<const char*> names = {"overdamped", "damped (mass m)", "periodic ring",
                                                 "finite adhesion (eps)"};
  return names;
}

const char* override_name(SuckerOverride o) {
  switch (o) {
    case SuckerOverride::adhere: return "adhere";
    case SuckerOverride::release: return "release";
    case SuckerOverride::fail: return "fail";
    default: return "none";
  }
}

CrawlerParams crawler_params(const LabSettings& s) {
  CrawlerParams p;
  p.suckers = s.suckers;
  p.wavelength = s.wavelength;
  p.mass = s.dynamics == DynamicsKind::damped ? s.mass : 0.0;
  p.adhesion_eps = s.dynamics == DynamicsKind::finite_adhesion ? s.adhesion_eps
                                                               : std::numeric_limits<double>::infinity();
  p.periodic = s.dynamics == DynamicsKind::periodic;
  return p;
}

TrainParams train_params(const LabSettings& s) {
  TrainParams p;
  p.crawler = crawler_params(s);
  p.arch = s.arch;
  p.centers = s.arch == ArchKind::central ? 1 : s.centers;
  p.seed = s.seed;
  p.steps_per_episode = s.steps_per_episode;
  return resolve(p);
}

LabState::LabState(const LabSettings& s) : history_a_(1, 0), history_b_(1, 0) {
  if (auto err = apply(s); !err.empty()) throw std::invalid_argument(err);
}

LabState::~LabState() = default;

std::string LabState::apply(const LabSettings& s) {
  const CrawlerParams p = crawler_params(s);
  if (auto err = validate(p); !err.empty()) return status_ = err.message;
  std::unique_ptr<Controller> controller;
  std::optional<GreedyPolicy> file_policy;
  try {
    switch (s.controller) {
      case ControllerKind::fixed:
        controller = make_fixed_policy(s.fixed_policy, p);
        if (!controller) return status_ = "unknown policy '" + s.fixed_policy + "'";
        break;
      case ControllerKind::file: {
        if (s.policy_path.empty()) return status_ = "policy: give a policy file or a run folder";
        PolicyArg arg = resolve_policy_arg(s.policy_path, p, "policy");
        controller = std::move(arg.controller);
        file_policy = std::move(arg.learned);
        break;
      }
      case ControllerKind::train: {
        const TrainParams tp = train_params(s);
        if (auto err = validate(tp); !err.empty()) return status_ = err.message;
        controller = make_fixed_policy("idle", p);  // until the first episode's greedy policy
        break;
      }
    }
  } catch (const std::exception& e) {
    return status_ = e.what();
  }
  std::unique_ptr<Rollout> rollout;
  try {
    rollout = std::make_unique<Rollout>(p, std::move(controller));
  } catch (const std::exception& e) {
    return status_ = e.what();
  }
  trainer_.reset();
  snapshot_ = {};
  settings_ = s;
  rollout_ = std::move(rollout);
  file_policy_ = std::move(file_policy);
  overrides_.assign(static_cast<size_t>(p.suckers), SuckerOverride::none);
  random_failures_ = 0;
  status_ = "showing " + controller_name() + ", Ns = " + std::to_string(p.suckers);
  reset();
  return {};
}

void LabState::set_steps_per_frame(int n) { steps_per_frame_ = std::clamp(n, 1, kMaxStepsPerFrame); }

void LabState::reset() {
  rollout_->reset(derive_seed(settings_.seed, kDisplayStream));
  rollout_->equilibrate();
  history_a_ = Recorder(crawler().suckers(), crawler().springs());
  history_b_ = Recorder(crawler().suckers(), crawler().springs());
  std::fill(overrides_.begin(), overrides_.end(), SuckerOverride::none);
  random_failures_ = 0;
  steps_since_reset_ = 0;
  push_overrides();
}

void LabState::push_overrides() {
  FailureSpec spec;
  spec.random_count = random_failures_;
  for (int i = 0; i < crawler().suckers(); ++i) {
    const SuckerOverride o = overrides_[static_cast<size_t>(i)];
    if (o == SuckerOverride::fail) spec.persistent.push_back(i);
    rollout_->force(i, o == SuckerOverride::adhere    ? Forced::adhere
                       : o == SuckerOverride::release ? Forced::release
                                                      : Forced::none);
  }
  rollout_->set_failures(spec);
}

void LabState::step() {
  rollout_->step();
  ++steps_since_reset_;
  history_a_.record(crawler(), failing());
  history_b_.record(crawler(), failing());
  // Staggered windows: each restarts at 2 kHistorySteps, so one always holds kHistorySteps or more.
  if (history_a_.size() >= 2 * kHistorySteps) history_a_.clear();
  if (history_b_.size() >= 2 * kHistorySteps || (steps_since_reset_ == kHistorySteps && history_b_.size() > 0))
    history_b_.clear();
}

void LabState::frame() {
  if (trainer_) trainer_->pump(kTrainSliceSeconds);
  take_snapshot();
  if (!playing_) return;
  try {
    for (int k = 0; k < steps_per_frame_; ++k) step();
  } catch (const NumericalInstability& e) {
    playing_ = false;
    status_ = std::string("paused: ") + e.what() + " (reset, or choose other dynamics)";
  }
}

const Recorder& LabState::history() const {
  return history_a_.size() >= history_b_.size() ? history_a_ : history_b_;
}

int LabState::recent_speed_steps() const {
  const auto n = static_cast<long long>(history().size());
  return n < 2 ? 0 : static_cast<int>(std::min<long long>(kSpeedWindow, n - 1));
}

double LabState::recent_speed() const {
  const Recorder& h = history();
  const auto n = static_cast<long long>(h.size());
  if (n < 2) return 0;
  const long long w = recent_speed_steps();
  const auto& cm = h.center_of_mass();
  return crawling_speed(crawler().params(), cm[static_cast<size_t>(n - 1 - w)], cm[static_cast<size_t>(n - 1)], w);
}

void LabState::set_override(int i, SuckerOverride o) {
  if (i < 0 || i >= crawler().suckers()) return;
  overrides_[static_cast<size_t>(i)] = o;
  push_overrides();
}

int LabState::override_count(SuckerOverride o) const {
  return static_cast<int>(std::count(overrides_.begin(), overrides_.end(), o));
}

void LabState::clear_overrides() {
  std::fill(overrides_.begin(), overrides_.end(), SuckerOverride::none);
  push_overrides();
}

void LabState::set_random_failures(int f) {
  random_failures_ = std::clamp(f, 0, crawler().suckers());
  push_overrides();
}

std::string LabState::start_training() {
  if (settings_.controller != ControllerKind::train) return status_ = "training: choose 'train live' as the controller";
  const TrainParams tp = train_params(settings_);
  if (auto err = validate(tp); !err.empty()) return status_ = err.message;
  trainer_.reset();
  snapshot_ = {};
  trainer_ = std::make_unique<TrainerThread>(tp);
  trainer_->set_episode_rate_limit(rate_limit_);
  status_ = "training " + std::string(arch_name(tp.arch)) + ", " + std::to_string(tp.steps_per_episode) +
            " steps per episode";
  return {};
}

void LabState::pause_training() {
  if (trainer_) trainer_->pause();
}

void LabState::resume_training() {
  if (trainer_) trainer_->resume();
}

void LabState::stop_training() {
  take_snapshot();
  trainer_.reset();
}

void LabState::set_episode_rate_limit(double per_second) {
  rate_limit_ = std::max(0.0, per_second);
  if (trainer_) trainer_->set_episode_rate_limit(rate_limit_);
}

bool LabState::wait_for_episodes(int episodes, double timeout_s) const {
  return trainer_ && trainer_->wait_for_episodes(episodes, timeout_s);
}

bool LabState::wait_for_speed_points(int points, double timeout_s) const {
  return trainer_ && trainer_->wait_for_speed_points(points, timeout_s);
}

void LabState::set_shown_policy(ShownPolicy s) {
  shown_ = s;
  play_snapshot_policy();
}

void LabState::take_snapshot() {
  if (!trainer_ || trainer_->version() == snapshot_.version) return;
  snapshot_ = trainer_->snapshot();
  if (!snapshot_.error.empty()) status_ = "training stopped: " + snapshot_.error;
  else if (snapshot_.finished) status_ = "training finished after " + std::to_string(snapshot_.steps) + " steps";
  play_snapshot_policy();
}

void LabState::play_snapshot_policy() {
  if (settings_.controller != ControllerKind::train || !snapshot_.greedy) return;
  const GreedyPolicy& g = *snapshot_.greedy;
  if (shown_ == ShownPolicy::greedy) {
    auto* played = dynamic_cast<GreedyController*>(&rollout_->controller());
    if (!played || !(played->policy() == g)) rollout_->set_controller(std::make_unique<GreedyController>(g));
    return;
  }
  // The learner's own rate: the episode's epsilon (a finished run's last, its exploration rate).
  const double eps = snapshot_.epsilon.empty() ? 0.0 : snapshot_.epsilon.back();
  auto* played = dynamic_cast<ExploringController*>(&rollout_->controller());
  if (!played || !(played->policy() == g) || played->epsilon() != eps)
    rollout_->set_controller(std::make_unique<ExploringController>(g, eps));
}

std::string LabState::controller_name() const {
  if (settings_.controller == ControllerKind::train) {
    std::string s(arch_name(settings_.arch));
    if (!trainer_ && snapshot_.g.empty()) return s + " (not trained yet)";
    const char* phase = snapshot_.phase == TrainPhase::exploration ? "policy exploration" : "training";
    if (snapshot_.finished) phase = "trained";
    else if (training_paused()) phase = "paused";
    // Says what the crawler plays, so that a picture of the lab explains itself.
    std::string shown = "greedy policy";
    if (auto* e = dynamic_cast<const ExploringController*>(&rollout_->controller())) {
      char eps[48];
      std::snprintf(eps, sizeof eps, "exploring, epsilon %.3g", e->epsilon());
      shown = eps;
    } else if (!snapshot_.greedy) {
      shown = "idle until the first episode";
    }
    return s + " " + shown + " (" + phase + ", episode " + std::to_string(snapshot_.episode) + ")";
  }
  if (settings_.controller == ControllerKind::file)
    return std::filesystem::path(settings_.policy_path).filename().string();
  return rollout_ ? rollout_->controller().name() : "none";
}

const GreedyPolicy* LabState::played_policy() const {
  if (auto* g = dynamic_cast<const GreedyController*>(&rollout_->controller())) return &g->policy();
  if (auto* e = dynamic_cast<const ExploringController*>(&rollout_->controller())) return &e->policy();
  return file_policy_ ? &*file_policy_ : nullptr;
}

}  // namespace crawlerlab::lab
