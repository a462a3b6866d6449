// One rollout: a controller playing a crawler, with failures and an optional recorder. Every
// place that plays a controller (evaluation, the video, kymograph and strip commands, the lab)
// steps a Rollout, so they all draw the same random numbers in the same order.
//
// One step: (controller, crawler) => adhesion => failures (random actions) => forced suckers
// => crawler.step => recorder.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "engine/crawler.h"
#include "engine/failures.h"
#include "engine/random.h"
#include "engine/recorder.h"
#include "learning/controller.h"

namespace crawlerlab {

// What the user forces on one sucker, over the controller and the failures (the lab's hand).
enum class Forced : std::uint8_t { none = 0, adhere = 1, release = 2 };

class Rollout {
 public:
  // A fresh crawler `p` played by `controller`, which must outlive the rollout.
  Rollout(const CrawlerParams& p, Controller& controller, const FailureSpec& failures = {}, std::uint64_t seed = 0);
  // A fresh crawler `p` played by a controller the rollout owns.
  Rollout(const CrawlerParams& p, std::unique_ptr<Controller> controller, const FailureSpec& failures = {},
          std::uint64_t seed = 0);
  Rollout(Rollout&&) = default;

  // Runs `steps` idle steps (no sucker adheres, no random draw); -1: params.equilibration_steps.
  void equilibrate(int steps = -1);
  // Plays one step: the controller acts, failures overwrite, forced suckers override, the
  // crawler steps, the recorder (if any) records.
  void step();
  // Plays `n` steps.
  void run(long long n);
  // Puts the crawler back to its initial condition and the random stream back to `seed`
  // (failures and forced suckers are kept; call equilibrate() next).
  void reset(std::uint64_t seed);

  // Records every following step into `r` (null: stop recording); `r` must outlive its use.
  void set_recorder(Recorder* r) { recorder_ = r; }
  // Replaces the failing suckers; the injector starts afresh.
  void set_failures(const FailureSpec& failures);
  // Plays from now on with `controller` (owned).
  void set_controller(std::unique_ptr<Controller> controller);
  // Forces sucker i (Forced::none gives it back to the controller).
  void force(int i, Forced f);

  const Crawler& crawler() const { return crawler_; }
  Controller& controller() const { return *controller_; }
  // 1 for each sucker that failed in the last step.
  std::span<const std::uint8_t> failing() const { return failures_.failing(); }
  // True when some sucker can fail.
  bool has_failures() const { return !failures_.none(); }

 private:
  Crawler crawler_;
  std::unique_ptr<Controller> owned_;
  Controller* controller_;
  FailureInjector failures_;
  Rng rng_;
  std::vector<std::uint8_t> adhesion_;
  std::vector<Forced> forced_;  // empty until a sucker is forced
  Recorder* recorder_ = nullptr;
};

}  // namespace crawlerlab
