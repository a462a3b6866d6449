#include "playback/playback.h"

#include <filesystem>

#include "io/errors.h"
#include "store/policy_arg.h"

namespace crawlerlab {

namespace {

std::unique_ptr<Controller> resolve(const PlaybackSpec& s, const std::string& where) {
  // Before anything indexes the suckers: a failing sucker outside the crawler is bad input.
  if (auto err = validate(s.failures, s.params.suckers); !err.empty()) throw InputError(where + "fail-sucker: " + err);
  if (s.run.empty()) return make_policy_arg(s.policy, s.params, where + "policy", s.audience);
  if (!std::filesystem::is_directory(s.run))
    throw InputError(where + "run: no training run folder '" + s.run + "'" +
                     (s.train_command.empty() ? "" : "; create it with: " + s.train_command));
  // A run folder resolves like a policy file: policy_arg knows the run layout.
  return make_policy_arg(s.run, s.params, where + "run", s.audience);
}

}  // namespace

Playback::Playback(const PlaybackSpec& spec, const std::string& where)
    : recorder_(spec.params.suckers, spring_count(spec.params)),
      rollout_(spec.params, resolve(spec, where), spec.failures, spec.seed) {
  caption_ = spec.caption.empty() ? policy_name() + ", Ns = " + std::to_string(spec.params.suckers) : spec.caption;
  rollout_.set_recorder(&recorder_);
  rollout_.equilibrate();
  persistent_ = spec.failures.persistent;
}

std::vector<std::uint8_t> Playback::failing_now() const {
  if (recorder_.size() > 0) return {rollout_.failing().begin(), rollout_.failing().end()};
  std::vector<std::uint8_t> f(static_cast<std::size_t>(crawler().suckers()), 0);
  for (int i : persistent_) f[static_cast<std::size_t>(i)] = 1;
  return f;
}

}  // namespace crawlerlab
