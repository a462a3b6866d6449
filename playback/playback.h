// A crawler played by a controller, every step recorded: what the video, kymograph and strip
// commands, the lab's exports and the Python module draw. It composes engine and learning
// pieces and resolves the policy through store/policy_arg.h; the drawing is in render/, the
// frame loops beside this file (strip_writer.h, video_writer.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/failures.h"
#include "engine/recorder.h"
#include "learning/rollout.h"
#include "store/audience.h"

namespace crawlerlab {

// What to play: crawler parameters, a policy (name or file) or a training run folder, failures.
struct PlaybackSpec {
  CrawlerParams params;
  std::string policy = "reference-hive";
  std::string run;              // a training run folder; when set, plays its best policy
  std::string train_command;    // shown when `run` is missing: how to create it
  std::string caption;          // empty: derived from the policy
  std::uint64_t seed = 1;
  FailureSpec failures;
  Audience audience = Audience::cli;  // whose words the messages about `policy` and `run` use
};

class Playback {
 public:
  // Resolves the policy (InputError naming `where` for an unknown policy or a missing run) and
  // equilibrates the crawler (params.equilibration_steps idle steps, not recorded).
  Playback(const PlaybackSpec& spec, const std::string& where);
  // The rollout records into this object's recorder: neither copied nor moved.
  Playback(const Playback&) = delete;
  Playback& operator=(const Playback&) = delete;

  // Plays one step and records it.
  void step() { rollout_.step(); }

  const Crawler& crawler() const { return rollout_.crawler(); }
  const Recorder& recorder() const { return recorder_; }
  const std::string& caption() const { return caption_; }
  std::string policy_name() const { return rollout_.controller().name(); }
  bool has_failures() const { return rollout_.has_failures(); }
  // 1 for each sucker failing now: in the last step played, or before any step the persistent
  // ones (so a picture of the first state shows them).
  std::vector<std::uint8_t> failing_now() const;

 private:
  Recorder recorder_;
  Rollout rollout_;
  std::string caption_;
  std::vector<int> persistent_;
};

}  // namespace crawlerlab
