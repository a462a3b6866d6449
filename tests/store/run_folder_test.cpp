// Run folders: a run trained into a folder, interrupted and resumed writes the same files as
// one that was not; a checkpoint resumes only its own configuration; what is written reads
// back as it was.
#include "store/run_folder.h"

#include <gtest/gtest.h>

#include "tests/learning/short_protocol.h"

#include <filesystem>
#include <map>
#include <unistd.h>

#include "io/atomic_file.h"
#include "store/config_toml.h"

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("crawlerlab_run_folder_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TrainParams short_params(ArchKind kind, int suckers, int centers) {
  return testing::short_protocol(kind, suckers, centers);
}

// Every file of the folder but summary.json, whose wall times differ from run to run.
std::map<std::string, std::string> folder_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != "summary.json") files[e.path().filename().string()] = read_file(e.path());
  return files;
}

class Resume : public ::testing::TestWithParam<ArchSpec> {};

TEST_P(Resume, InterruptedTwiceAndResumedEqualsUninterrupted) {
  const ArchSpec a = GetParam();
  const TrainParams p = short_params(a.kind, a.suckers, a.centers);
  const std::string name(arch_name(a.kind));
  const fs::path whole = fresh_dir("whole_" + name), parts = fresh_dir("parts_" + name);
  {
    const RunFolder run = RunFolder::create(whole, p);
    Trainer t(p);
    ASSERT_EQ(run.train(t), TrainStatus::done);
  }
  // Stop once in training (the 30th boundary) and once in exploration (its first boundary).
  int boundaries = 0, exploring = 0;
  TrainHooks hooks;
  hooks.on_episode = [&](const EpisodeInfo& info) { exploring += info.report->row->phase == TrainPhase::exploration; };
  hooks.should_stop = [&] { return ++boundaries == 30 || exploring == 1; };
  const RunFolder run = RunFolder::create(parts, p);
  Trainer first(p);
  ASSERT_EQ(run.train(first, hooks), TrainStatus::interrupted);
  ASSERT_TRUE(run.has_checkpoint());
  ASSERT_FALSE(run.complete());
  ASSERT_TRUE(fs::exists(parts / "learning_curve.csv"));
  auto second = RunFolder::open(parts, "--resume").resume();
  ASSERT_EQ(run.train(*second, hooks), TrainStatus::interrupted);
  ASSERT_EQ(second->phase(), TrainPhase::exploration);
  auto third = RunFolder::open(parts, "--resume").resume();
  ASSERT_EQ(run.train(*third, hooks), TrainStatus::done);

  EXPECT_FALSE(run.has_checkpoint());
  EXPECT_TRUE(run.complete());
  const auto w = folder_files(whole), r = folder_files(parts);
  ASSERT_EQ(w.size(), r.size());
  for (const auto& [file, bytes] : w) {
    ASSERT_TRUE(r.count(file)) << file;
    EXPECT_TRUE(r.at(file) == bytes) << file << " differs after resume";
  }
  // The summary agrees with the trainer, wall times aside.
  const RunSummary s = RunFolder::open(parts, "RUN").read_summary();
  EXPECT_EQ(s.learning_steps, third->learning_steps());
  EXPECT_EQ(s.unique_policies, static_cast<int>(third->policies().policies().size()));
  EXPECT_EQ(s.best_velocity, third->policies().policies()[static_cast<size_t>(third->policies().best())].velocity);
  fs::remove_all(whole);
  fs::remove_all(parts);
}

INSTANTIATE_TEST_SUITE_P(Architectures, Resume,
                         ::testing::Values(ArchSpec{ArchKind::hive, 5, 0}, ArchSpec{ArchKind::distributed, 5, 0},
                                           ArchSpec{ArchKind::cc, 6, 2}),
                         [](const auto& info) { return std::string(info.param.kind == ArchKind::hive ? "hive"
                                                                   : info.param.kind == ArchKind::cc ? "cc"
                                                                                                     : "distributed"); });

TEST(RunFolder, CheckpointResumesOnlyItsOwnConfiguration) {
  TrainParams p = short_params(ArchKind::hive, 5, 0);
  const fs::path dir = fresh_dir("other");
  const RunFolder run = RunFolder::create(dir, p);
  TrainHooks hooks;
  hooks.should_stop = [] { return true; };
  Trainer t(p);
  ASSERT_EQ(run.train(t, hooks), TrainStatus::interrupted);
  // Any field of the configuration, here one the old hand-made digest did not list.
  toml::table doc = train_config_document(p);
  doc["training"].as_table()->insert_or_assign("checkpoint_seconds", 12.0);
  write_file_atomic(dir / "config.toml", toml_text(doc));
  EXPECT_THROW(RunFolder::open(dir, "--resume").resume(), FileError);
  fs::remove_all(dir);
}

TEST(RunFolder, ReadsBackWhatItWrote) {
  const TrainParams p = short_params(ArchKind::cc, 6, 2);
  const fs::path dir = fresh_dir("readback");
  const RunFolder run = RunFolder::create(dir, p);
  Trainer t(p);
  ASSERT_EQ(run.train(t), TrainStatus::done);
  EXPECT_THROW(RunFolder::create(dir, p), InputError) << "a folder holds one run";
  const RunFolder back = RunFolder::open(dir, "RUN_DIR");
  EXPECT_EQ(toml_text(train_config_document(back.params())), toml_text(train_config_document(p)));
  const PolicySet set = back.read_policies();
  ASSERT_EQ(set.policies().size(), t.policies().policies().size());
  for (size_t i = 0; i < set.policies().size(); ++i) {
    EXPECT_EQ(set.policies()[i].policy.actions, t.policies().policies()[i].policy.actions);
    EXPECT_EQ(set.policies()[i].velocity, t.policies().policies()[i].velocity);
    EXPECT_EQ(set.policies()[i].multiplicity, t.policies().policies()[i].multiplicity);
  }
  const auto curve = back.read_curve();
  ASSERT_EQ(curve.size(), t.curve().size());
  EXPECT_EQ(curve.back().g, t.curve().back().g);
  EXPECT_EQ(back.read_summary().converged_episode, t.converged_episode() > 0 ? t.converged_episode() : -1);
  EXPECT_EQ(run_name(p), "cc-ns6-k2-seed42");
  fs::remove_all(dir);
}

// Writes policies.csv and policies.npy from one input of the policies fuzz target: the CSV, a
// NUL byte, then the NPY bytes.
void write_policy_files(const fs::path& dir, const std::string& input) {
  const size_t nul = input.find('\0');
  write_file_atomic(dir / "policies.csv", input.substr(0, nul));
  write_file_atomic(dir / "policies.npy", input.substr(nul + 1));
}

// Found by fuzz_policies: a policies.npy of doubles cast 1e300 to int (undefined behaviour,
// which clang's UBSan reports; GCC's leaves float casts out) and read 0.5 as action 0, which
// fails here in any build. Both are refused, naming the file.
TEST(RunFolder, ReadPoliciesRefusesValuesThatAreNotActions) {
  TrainParams p;
  p.crawler.suckers = 4;
  const fs::path dir = fresh_dir("bad_policies");
  const RunFolder run = RunFolder::create(dir, resolve(p));
  const std::string input = read_file("tests/store/data/policies_huge_double.bin");
  write_policy_files(dir, input);
  try {
    (void)run.read_policies();
    FAIL() << "1e300 read as an action";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("policies.npy row 0"), std::string::npos) << e.what();
  }
  // The same file with 0.5 in place of 1e300 (the first value of the matrix).
  const double big = 1e300, v = 0.5;
  std::string half = input;
  const size_t at = half.find(std::string(reinterpret_cast<const char*>(&big), sizeof big));
  ASSERT_NE(at, std::string::npos);
  half.replace(at, sizeof v, reinterpret_cast<const char*>(&v), sizeof v);
  write_policy_files(dir, half);
  EXPECT_THROW((void)run.read_policies(), InputError) << "0.5 read as action 0";
  fs::remove_all(dir);
}

TEST(RunFolder, OpenNamesWhatIsMissing) {
  const fs::path dir = fresh_dir("missing");
  try {
    RunFolder::open(dir, "--resume");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no such folder"), std::string::npos) << e.what();
  }
  fs::create_directories(dir);
  try {
    RunFolder::open(dir, "RUN_DIR");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds no run"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crawlerlab
