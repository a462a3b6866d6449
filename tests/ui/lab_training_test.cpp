// Live training as the lab shows it, without a window: the crawler on screen plays the current
// greedy policy unless "exploring" is chosen, the run starts at the class pace, the greedy
// policy's speed curve gets points that are evaluate()'s velocities, and the speed evaluator
// measures what crawlerlab eval would.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/exploring_controller.h"
#include "ui/lab/greedy_speed.h"
#include "ui/lab/lab_state.h"

namespace crawlerlab::lab {
namespace {

// Hive with short episodes, so that a few episodes take a fraction of a second.
LabSettings hive_settings() {
  LabSettings s;
  s.controller = ControllerKind::train;
  s.arch = ArchKind::hive;
  s.steps_per_episode = 600;
  return s;
}

GreedyPolicy reference_hive_policy() {
  GreedyPolicy p;
  p.spec = {ArchKind::hive, 12, 1};
  const StateActions ref = reference_hive_actions();
  p.actions.emplace_back(ref.begin(), ref.end());
  return p;
}

TEST(LabTraining, ShowsTheGreedyPolicyByDefault) {
  LabState state(hive_settings());
  EXPECT_EQ(state.episode_rate_limit(), LabState::kClassEpisodeRate) << "a class pace by default";
  EXPECT_EQ(state.shown_policy(), ShownPolicy::greedy);
  state.set_episode_rate_limit(0);
  ASSERT_EQ(state.start_training(), "");
  ASSERT_TRUE(state.wait_for_episodes(2, 30.0));
  state.frame();
  const TrainSnapshot& snap = state.train_snapshot();
  ASSERT_TRUE(snap.greedy.has_value());
  // The crawler plays exactly the run's greedy policy, and says so.
  ASSERT_NE(state.played_policy(), nullptr);
  EXPECT_EQ(*state.played_policy(), *snap.greedy);
  EXPECT_NE(state.controller_name().find("greedy policy"), std::string::npos) << state.controller_name();

  state.set_shown_policy(ShownPolicy::exploring);
  EXPECT_NE(state.controller_name().find("exploring"), std::string::npos) << state.controller_name();
  // The policy under the random actions is still the greedy one (Save policy saves it).
  ASSERT_NE(state.played_policy(), nullptr);
  EXPECT_EQ(*state.played_policy(), *state.train_snapshot().greedy);
  state.set_shown_policy(ShownPolicy::greedy);
  EXPECT_NE(state.controller_name().find("greedy policy"), std::string::npos) << state.controller_name();
  state.stop_training();
}

TEST(LabTraining, GreedySpeedCurveGetsPoints) {
  LabState state(hive_settings());
  state.set_episode_rate_limit(0);
  ASSERT_EQ(state.start_training(), "");
  ASSERT_TRUE(state.wait_for_speed_points(3, 60.0)) << "no speed points within a minute";
  state.frame();
  const TrainSnapshot& snap = state.train_snapshot();
  ASSERT_GE(snap.speed.size(), 3u);
  for (std::size_t k = 0; k < snap.speed.size(); ++k) {
    EXPECT_LT(snap.speed[k].episode, static_cast<int>(snap.g.size())) << "a point of an episode the curve has";
    EXPECT_TRUE(std::isfinite(snap.speed[k].vbar));
    if (k > 0) {
      EXPECT_GT(snap.speed[k].episode, snap.speed[k - 1].episode) << "episodes in order";
    }
  }
  state.stop_training();
}

// Without threads (the browser), the frame loop pumps the run: the same episodes, the same
// greedy policies and G as on a thread, the demo pace as at most one episode per pump, no
// progress while paused, and speed points measured in the pumps.
TEST(LabTraining, FrameSlicesTrainAsTheThreadDoes) {
  const TrainParams tp = train_params(hive_settings());
  ASSERT_TRUE(validate(tp).message.empty());
  constexpr int kEpisodes = 12;
  TrainerThread threaded(tp, WorkerMode::threads);
  ASSERT_TRUE(threaded.wait_for_episodes(kEpisodes, 60.0));
  threaded.pause();
  TrainerThread sliced(tp, WorkerMode::frame_slices);
  EXPECT_EQ(sliced.version(), 0) << "nothing runs before the first pump";
  ASSERT_TRUE(sliced.wait_for_episodes(kEpisodes, 60.0));
  const TrainSnapshot a = threaded.snapshot(), b = sliced.snapshot();
  ASSERT_GE(a.g.size(), static_cast<std::size_t>(kEpisodes));
  ASSERT_GE(b.g.size(), static_cast<std::size_t>(kEpisodes));
  for (int e = 0; e < kEpisodes; ++e) {
    EXPECT_EQ(a.g[static_cast<std::size_t>(e)], b.g[static_cast<std::size_t>(e)]) << "episode " << e;
    EXPECT_EQ(a.epsilon[static_cast<std::size_t>(e)], b.epsilon[static_cast<std::size_t>(e)]) << "episode " << e;
  }
  ASSERT_TRUE(sliced.wait_for_speed_points(2, 60.0)) << "the speed curve is measured in the pumps";

  sliced.pause();
  const std::size_t held = sliced.snapshot().g.size();
  for (int k = 0; k < 5; ++k) sliced.pump(0.01);
  EXPECT_EQ(sliced.snapshot().g.size(), held) << "paused: no episode";
  sliced.resume();
  sliced.set_episode_rate_limit(1e-3);  // the next episode is due in a quarter of an hour
  for (int k = 0; k < 5; ++k) sliced.pump(0.01);
  EXPECT_EQ(sliced.snapshot().g.size(), held) << "under a slow pace the next episode is not due yet";
  sliced.set_episode_rate_limit(100);  // due again after 10 ms, and paced: one episode per pump
  for (int k = 0; k < 3; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    sliced.pump(0.05);
  }
  EXPECT_EQ(sliced.snapshot().g.size(), held + 3) << "one episode per pump under a pace";
  threaded.resume();
}

TEST(LabTraining, SpeedEvaluatorMeasuresWhatEvalReports) {
  const CrawlerParams p = crawler_params(LabSettings{});
  std::mutex mu;
  std::condition_variable cv;
  std::vector<SpeedPoint> got;
  {
    GreedySpeedEvaluator ev(p, [&](std::vector<SpeedPoint> points) {
      std::lock_guard lock(mu);
      got.insert(got.end(), points.begin(), points.end());
      cv.notify_all();
    });
    ev.submit(4, reference_hive_policy());
    std::unique_lock lock(mu);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return !got.empty(); }));
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].episode, 4);
  GreedyController c(reference_hive_policy());
  EvalOptions opt;
  opt.steps = GreedySpeedEvaluator::kSteps;
  EXPECT_EQ(got[0].vbar, evaluate(p, c, opt).velocity) << "the lanes give evaluate()'s bits";
}

TEST(LabTraining, ExploringControllerIsGreedyAtEpsilonZero) {
  const CrawlerParams p = crawler_params(LabSettings{});
  Crawler a(p);
  ExploringController explore(reference_hive_policy(), 0.0);
  GreedyController greedy(reference_hive_policy());
  ExploringController random(reference_hive_policy(), 1.0);
  Rng r1(1), r2(2), r3(3);
  std::vector<std::uint8_t> x(12), y(12), z(12);
  int differs = 0;
  for (int k = 0; k < 500; ++k) {
    explore.act(a, r1, x);
    greedy.act(a, r2, y);
    random.act(a, r3, z);
    ASSERT_EQ(x, y) << "step " << k;
    differs += x != z;
    a.step(y);
  }
  EXPECT_GT(differs, 100) << "epsilon 1 acts at random";
}

}  // namespace
}  // namespace crawlerlab::lab
