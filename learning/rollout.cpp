#include "learning/rollout.h"

#include <stdexcept>

namespace crawlerlab {

Rollout::Rollout(const CrawlerParams& p, Controller& controller, const FailureSpec& failures, std::uint64_t seed)
    : crawler_(p),
      controller_(&controller),
      failures_(failures, p.suckers),
      rng_(seed),
      adhesion_(static_cast<std::size_t>(p.suckers), 0) {}

Rollout::Rollout(const CrawlerParams& p, std::unique_ptr<Controller> controller, const FailureSpec& failures,
                 std::uint64_t seed)
    : crawler_(p),
      owned_(std::move(controller)),
      controller_(owned_.get()),
      failures_(failures, p.suckers),
      rng_(seed),
      adhesion_(static_cast<std::size_t>(p.suckers), 0) {
  if (!controller_) throw std::invalid_argument("Rollout: no controller");
}

void Rollout::equilibrate(int steps) { crawler_.idle_steps(steps >= 0 ? steps : crawler_.params().equilibration_steps); }

void Rollout::step() {
  // The order of the random draws (controller, then failures) is part of every stored result.
  controller_->act(crawler_, rng_, adhesion_);
  failures_.apply(adhesion_, rng_);
  for (std::size_t i = 0; i < forced_.size(); ++i) {
    if (forced_[i] == Forced::adhere) adhesion_[i] = 1;
    if (forced_[i] == Forced::release) adhesion_[i] = 0;
  }
  crawler_.step(adhesion_);
  if (recorder_) recorder_->record(crawler_, failures_.failing());
}

void Rollout::run(long long n) {
  // With nothing between controller and crawler, the controller may fuse its steps.
  if (!recorder_ && forced_.empty() && failures_.none()) {
    controller_->play(crawler_, rng_, adhesion_, n);
    return;
  }
  for (long long s = 0; s < n; ++s) step();
}

void Rollout::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  crawler_.reset();
}

void Rollout::set_failures(const FailureSpec& failures) { failures_ = FailureInjector(failures, crawler_.suckers()); }

void Rollout::set_controller(std::unique_ptr<Controller> controller) {
  if (!controller) throw std::invalid_argument("Rollout: no controller");
  owned_ = std::move(controller);
  controller_ = owned_.get();
}

void Rollout::force(int i, Forced f) {
  if (i < 0 || i >= crawler_.suckers()) return;
  if (forced_.empty() && f == Forced::none) return;
  if (forced_.empty()) forced_.assign(static_cast<std::size_t>(crawler_.suckers()), Forced::none);
  forced_[static_cast<std::size_t>(i)] = f;
}

}  // namespace crawlerlab
