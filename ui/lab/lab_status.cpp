#include "ui/lab/lab_status.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "learning/fixed_policies.h"
#include "ui/lab/view_layout.h"

namespace crawlerlab::lab {

namespace {

const char* phase_name(TrainPhase p) {
  switch (p) {
    case TrainPhase::training: return "training";
    case TrainPhase::exploration: return "exploration";
    case TrainPhase::done: return "done";
  }
  return "training";
}

bool is_pi_h(const GreedyPolicy& g) {
  if (g.spec.kind != ArchKind::hive || g.actions.size() != 1) return false;
  const StateActions ref = reference_hive_actions();
  return std::equal(ref.begin(), ref.end(), g.actions[0].begin(), g.actions[0].end());
}

}  // namespace

nlohmann::json lab_status(const LabState& state, const LabUi* ui, const FrameCounters& frames, const SpeedRun* run,
                          const std::string& error) {
  const LabSettings& s = state.settings();
  nlohmann::json j = {
      {"frames", frames.frames},
      {"fps", frames.fps},
      {"first_frame_ms", frames.first_frame_ms},
      {"width", frames.width},
      {"height", frames.height},
      {"t", state.crawler().time()},
      {"suckers", state.crawler().suckers()},
      {"playing", state.playing()},
      {"message", state.status()},
      {"policy", nullptr},
      {"arch", nullptr},
  };
  if (s.controller == ControllerKind::fixed) j["policy"] = s.fixed_policy;
  if (s.controller == ControllerKind::file) j["policy"] = s.policy_path;
  if (s.controller == ControllerKind::train) {
    const TrainSnapshot& snap = state.train_snapshot();
    j["arch"] = std::string(arch_name(s.arch));
    j["episode"] = snap.g.size();
    j["phase_episode"] = snap.episode;
    j["attempt"] = snap.attempt;
    j["phase"] = snap.finished ? "done" : phase_name(snap.phase);
    if (snap.greedy) {
      j["greedy_policy"] = flatten(*snap.greedy);
      j["greedy_name"] = is_pi_h(*snap.greedy) ? nlohmann::json("pi_H") : nlohmann::json(nullptr);
    }
  }
  j["overrides"] = {{"adhere", state.override_count(SuckerOverride::adhere)},
                    {"release", state.override_count(SuckerOverride::release)},
                    {"fail", state.override_count(SuckerOverride::fail)},
                    {"random", state.random_failures()}};
  if (ui && ui->crawler_viewport.area.w > 0) {
    const render::Rect& a = ui->crawler_viewport.area;
    std::vector<double> xs;
    for (int i = 0; i < state.crawler().suckers(); ++i) xs.push_back(sucker_screen_x(ui->crawler_viewport, state.crawler(), i));
    j["view"] = {{"x", a.x}, {"y", a.y}, {"w", a.w}, {"h", a.h}, {"sucker_x", xs}};
  }
  if (ui && ui->probe) {
    nlohmann::json w = nlohmann::json::object();
    for (const auto& [name, r] : *ui->probe) w[name] = {r.x, r.y, r.z, r.w};
    j["widgets"] = w;
  }
  if (run) {
    j["steps"] = run->steps_done();
    j["sim_seconds"] = run->seconds();
    if (run->done()) j["velocity"] = run->velocity();
  }
  if (!error.empty()) j["error"] = error;
  return j;
}

}  // namespace crawlerlab::lab
