// What the browser's page is made of, without a browser: its link's parameters, simulate's
// protocol played by the lab (the velocity simulate reports, to the bit), and the status JSON
// that its tests read.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/errors.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "ui/lab/lab_link.h"
#include "ui/lab/lab_status.h"
#include "ui/lab/speed_run.h"
#include "ui/lab/view_layout.h"

namespace crawlerlab::lab {
namespace {

TEST(LabLink, ReadsTheDemoLinks) {
  LabLink a = parse_lab_link("?policy=reference-hive&suckers=12");
  EXPECT_EQ(a.settings.controller, ControllerKind::fixed);
  EXPECT_EQ(a.settings.fixed_policy, "reference-hive");
  EXPECT_EQ(a.settings.suckers, 12);
  EXPECT_FALSE(a.train);
  EXPECT_EQ(a.steps, 0);

  LabLink b = parse_lab_link("train=hive&suckers=10&rate=20");
  EXPECT_EQ(b.settings.controller, ControllerKind::train);
  EXPECT_EQ(b.settings.arch, ArchKind::hive);
  EXPECT_TRUE(b.train);
  EXPECT_EQ(b.rate, 20);
  EXPECT_EQ(b.settings.suckers, 10);

  LabLink c = parse_lab_link("?fail=3&steps=20000&policy=pulse");
  EXPECT_EQ(c.fail, 3);
  EXPECT_EQ(c.steps, 20000);
  EXPECT_EQ(c.settings.fixed_policy, "pulse");

  LabLink d = parse_lab_link("");
  EXPECT_EQ(d.settings.suckers, LabSettings{}.suckers) << "no parameters: the lab's defaults";
  EXPECT_EQ(d.rate, LabState::kClassEpisodeRate);
  EXPECT_EQ(parse_lab_link("train=cc-hive&centers=3").settings.centers, 3);
  EXPECT_EQ(parse_lab_link("policy=reference%2Dhive").settings.fixed_policy, "reference-hive") << "%-escapes";
}

TEST(LabLink, RefusesBadParametersNamingThem) {
  const std::pair<const char*, const char*> cases[] = {
      {"?suckers=1", "suckers=1"},        {"?suckers=twelve", "suckers=twelve"},
      {"?suckers=", "suckers="},          {"?policy=nope", "policy=nope"},
      {"?train=swarm", "train=swarm"},    {"?rate=-1", "rate=-1"},
      {"?fail=13", "fail=13"},            {"?steps=0", "steps=0"},
      {"?steps=9999999999", "steps="},    {"?speed=3", "speed"},
      {"?suckers=8&suckers=9", "twice"},  {"?policy=pulse&train=hive", "not both"},
      {"?train=hive&steps=100", "steps"},
  };
  for (const auto& [query, named] : cases) {
    try {
      parse_lab_link(query);
      ADD_FAILURE() << query << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << query << ": " << e.what();
    }
  }
}

// The steps=S link measures what `crawlerlab simulate --steps S [--fail F]` reports: same
// crawler, equilibration, policy, failures and seed; the same bits.
TEST(LabLink, SpeedRunMeasuresWhatSimulateReports) {
  for (int fail : {0, 3}) {
    LabSettings s;
    s.suckers = 12;
    s.fixed_policy = "reference-hive";
    SpeedRun run(s, fail, 20000);
    EXPECT_FALSE(run.done());
    int slices = 0;
    while (!run.advance(0.0)) ++slices;
    EXPECT_EQ(run.steps_done(), 20000);
    EXPECT_GT(slices, 0) << "played in slices";
    auto policy = make_fixed_policy("reference-hive", crawler_params(s));
    EvalOptions eo;
    eo.steps = 20000;
    eo.seed = SpeedRun::kSeed;
    eo.failures.random_count = fail;
    const EvalResult r = evaluate(crawler_params(s), *policy, eo);
    EXPECT_EQ(run.velocity(), r.velocity) << "fail=" << fail;
    EXPECT_GT(run.seconds(), 0);
  }
  LabSettings t;
  t.controller = ControllerKind::train;
  EXPECT_THROW(SpeedRun(t, 0, 100), InputError) << "a training run has no policy to measure";
}

TEST(LabLink, StatusSaysWhatPlaysAndWhatTrainingLearned) {
  LabSettings s;
  s.fixed_policy = "reference-hive";
  LabState state(s);
  SpeedRun run(s, 0, 300);
  FrameCounters f;
  f.frames = 7;
  f.width = 1280;
  f.height = 800;
  nlohmann::json j = lab_status(state, nullptr, f, &run, "");
  EXPECT_EQ(j["frames"], 7);
  EXPECT_EQ(j["width"], 1280);
  EXPECT_EQ(j["policy"], "reference-hive");
  EXPECT_TRUE(j["arch"].is_null());
  EXPECT_EQ(j["steps"], 0);
  EXPECT_FALSE(j.contains("velocity")) << "no velocity before the steps are done";
  EXPECT_FALSE(j.contains("error"));
  while (!run.advance(1.0)) {
  }
  j = lab_status(state, nullptr, f, &run, "suckers=1: bad");
  EXPECT_EQ(j["velocity"], run.velocity());
  EXPECT_EQ(j["error"], "suckers=1: bad");
  EXPECT_GT(j["t"].get<double>(), 0);
  EXPECT_FALSE(j.contains("view")) << "no panel, no view";
  state.set_override(4, SuckerOverride::fail);
  state.set_override(6, SuckerOverride::adhere);
  LabUi ui;
  ui.crawler_viewport = follow_crawler(state.crawler(), render::Rect{100, 50, 800, 200});
  j = lab_status(state, &ui, f, nullptr, "");
  EXPECT_EQ(j["overrides"]["fail"], 1);
  EXPECT_EQ(j["overrides"]["adhere"], 1);
  EXPECT_EQ(j["overrides"]["release"], 0);
  ASSERT_EQ(j["view"]["sucker_x"].size(), 12u);
  EXPECT_EQ(sucker_at(ui.crawler_viewport, state.crawler(), j["view"]["sucker_x"][4].get<float>(), 150.f), 4)
      << "the x the status gives is where a click finds the sucker";

  LabSettings t;
  t.controller = ControllerKind::train;
  t.arch = ArchKind::hive;
  t.steps_per_episode = 600;
  LabState training(t);
  training.set_episode_rate_limit(0);
  ASSERT_EQ(training.start_training(), "");
  ASSERT_TRUE(training.wait_for_episodes(3, 30.0));
  training.frame();
  j = lab_status(training, nullptr, f, nullptr, "");
  EXPECT_EQ(j["arch"], "hive");
  EXPECT_GE(j["episode"].get<int>(), 3);
  EXPECT_EQ(j["phase"], "training");
  ASSERT_TRUE(j.contains("greedy_policy"));
  EXPECT_EQ(j["greedy_policy"].size(), 8u) << "the hive's one table of 8 states";
  const bool pi_h = j["greedy_policy"] == nlohmann::json({0, 0, 1, 0, 1, 0, 0, 1});
  EXPECT_EQ(j["greedy_name"].is_string(), pi_h) << "greedy_name says pi_H exactly when it is";
  training.stop_training();
}

}  // namespace
}  // namespace crawlerlab::lab
