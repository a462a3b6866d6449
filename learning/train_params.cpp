#include "learning/train_params.h"

#include <cmath>
#include <cstdio>

namespace crawlerlab {

TrainParams resolve(TrainParams p) {
  const ArchKind k = p.arch.kind;
  p.arch.suckers = p.crawler.suckers;
  if (k == ArchKind::central) p.arch.centers = 1;
  if (!has_centers(k)) p.arch.centers = 0;
  const bool centres = has_centers(k);
  if (p.steps_per_episode == 0) {
    switch (k) {
      case ArchKind::hive: p.steps_per_episode = 6000; break;
      case ArchKind::distributed: p.steps_per_episode = 54000; break;
      case ArchKind::central: p.steps_per_episode = 1000000; break;
      case ArchKind::cc_hive: p.steps_per_episode = p.arch.centers == 2 ? 60000 : 20000; break;
      case ArchKind::cc: p.steps_per_episode = p.arch.centers == 2 ? 100000 : 20000; break;
    }
  }
  if (p.retry_extra_steps == 0) p.retry_extra_steps = centres ? 20000 : 6000;
  if (p.exploration_steps == 0) p.exploration_steps = centres ? 20000 : 6000;
  if (p.plateau_threshold == 0) p.plateau_threshold = k == ArchKind::central ? 0.005 : 0.01;
  struct Rates { double alpha, epsilon; };
  const Rates r = k == ArchKind::hive ? Rates{0.001, 0.01}
                : k == ArchKind::distributed ? Rates{0.005, 0.006}
                : k == ArchKind::cc_hive ? Rates{0.005, 0.02}
                : k == ArchKind::cc ? Rates{0.01, 0.01}
                : Rates{0.2, 0.1};
  if (p.exploration_alpha < 0) p.exploration_alpha = r.alpha;
  if (p.exploration_epsilon < 0) p.exploration_epsilon = r.epsilon;
  return p;
}

namespace {
bool rate(double v) { return std::isfinite(v) && v >= 0 && v <= 1; }
}  // namespace

std::string validate(const TrainParams& p) {
  if (auto err = validate(p.crawler); !err.empty()) return err;
  if (p.crawler.periodic) return "periodic: training supports the open crawler only";
  ArchSpec spec = p.arch;
  spec.suckers = p.crawler.suckers;
  if (auto err = validate(spec); !err.empty()) return err;
  if (!(std::isfinite(p.gamma) && p.gamma >= 0 && p.gamma < 1)) return "gamma must be in [0, 1)";
  if (!rate(p.epsilon_start)) return "epsilon_start must be in [0, 1]";
  if (!rate(p.epsilon_end)) return "epsilon_end must be in [0, 1]";
  if (!rate(p.alpha_start)) return "alpha_start must be in [0, 1]";
  if (!rate(p.alpha_end)) return "alpha_end must be in [0, 1]";
  if (!rate(p.exploration_alpha)) return "exploration_alpha must be in [0, 1]";
  if (!rate(p.exploration_epsilon)) return "exploration_epsilon must be in [0, 1]";
  if (p.schedule_episodes < 1) return "schedule_episodes must be >= 1";
  if (p.max_episodes < 1) return "max_episodes must be >= 1";
  if (p.max_attempts < 1) return "max_attempts must be >= 1";
  if (p.steps_per_episode < 1) return "steps_per_episode must be >= 1";
  if (p.retry_extra_steps < 0) return "retry_extra_steps must be >= 0";
  if (p.plateau_start < 1) return "plateau_start must be >= 1";
  if (p.plateau_window < 1) return "plateau_window must be >= 1";
  if (!(std::isfinite(p.plateau_threshold) && p.plateau_threshold > 0)) return "plateau_threshold must be > 0";
  if (p.plateau_decimals < 0 || p.plateau_decimals > 15) return "plateau_decimals must be in 0..15";
  if (p.exploration_episodes < 0) return "exploration_episodes must be >= 0";
  if (p.exploration_steps < 1) return "exploration_steps must be >= 1";
  if (p.eval_steps < 1) return "eval_steps must be >= 1";
  if (p.best_count < 1) return "best_count must be >= 1";
  if (!(std::isfinite(p.checkpoint_seconds) && p.checkpoint_seconds >= 0)) return "checkpoint_seconds must be >= 0";
  if (!(p.max_table_gb > 0)) return "max_table_gb must be > 0";
  const double bytes = table_memory_bytes(spec);
  if (bytes > p.max_table_gb * 1e9) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "max_table_gb is %g GB, but the Q tables of %s on %d suckers would need %.3g GB (%.0f bytes): refused",
                  p.max_table_gb, std::string(arch_name(spec.kind)).c_str(), spec.suckers, bytes / 1e9, bytes);
    return buf;
  }
  return {};
}

}  // namespace crawlerlab
