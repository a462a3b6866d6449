// Run folders: a run trained into a folder, interrupted and resumed writes the same files as
// one that was not; a checkpoint resumes only its own configuration; what is written reads
// back as it was.
#include "store/run_folder.h"

#include <gtest/gtest.h>

#include "tests/learning/short_protocol.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <unistd.h>

#include "io/atomic_file.h"
#include "store/config_toml.h"
#include "store/run_naming.h"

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

TEST(RunFolder, DistributedResumesInTheGreedyEpisodeOfAFrozenAgentAndAfterIt) {
  // A frozen agent plays its next episode greedily, then at the floor epsilon: a checkpoint
  // between the two, and one after, must carry which one comes.
  // A floor of 0.05 (not 0.001) so that the greedy and the floor episode surely differ.
  TrainParams p = short_params(ArchKind::distributed, 5, 0);
  p.schedule.epsilon_end = 0.05;
  const fs::path whole = fresh_dir("whole_frozen"), parts = fresh_dir("parts_frozen");
  {
    const RunFolder run = RunFolder::create(whole, p);
    Trainer t(p);
    ASSERT_EQ(run.train(t), TrainStatus::done);
  }
  int first_frozen = -1, episodes = 0, stops = 0;
  TrainHooks hooks;
  hooks.on_episode = [&](const EpisodeInfo& info) {
    ++episodes;
    if (first_frozen < 0 && info.report->row->phase == TrainPhase::training && info.report->frozen_tables > 0)
      first_frozen = episodes;
  };
  hooks.should_stop = [&] {
    const bool stop = first_frozen > 0 && (episodes == first_frozen || episodes == first_frozen + 1);
    stops += stop;
    return stop;
  };
  const RunFolder run = RunFolder::create(parts, p);
  Trainer first(p);
  ASSERT_EQ(run.train(first, hooks), TrainStatus::interrupted);
  auto second = RunFolder::open(parts, "--resume").resume();
  ASSERT_EQ(run.train(*second, hooks), TrainStatus::interrupted);
  auto third = RunFolder::open(parts, "--resume").resume();
  ASSERT_EQ(run.train(*third, hooks), TrainStatus::done);
  EXPECT_EQ(stops, 2);
  const auto w = folder_files(whole), r = folder_files(parts);
  ASSERT_EQ(w.size(), r.size());
  for (const auto& [file, bytes] : w) {
    ASSERT_TRUE(r.count(file)) << file;
    EXPECT_TRUE(r.at(file) == bytes) << file << " differs after resume";
  }
  fs::remove_all(whole);
  fs::remove_all(parts);
}

TEST(RunFolder, CheckpointResumesOnlyItsOwnConfiguration) {
  TrainParams p = short_params(ArchKind::hive, 5, 0);
  const fs::path dir = fresh_dir("other");
  const RunFolder run = RunFolder::create(dir, p);
  TrainHooks hooks;
  hooks.should_stop = [] { return true; };
  Trainer t(p);
  ASSERT_EQ(run.train(t, hooks), TrainStatus::interrupted);
  // Any field of the configuration changes the digest, here one a hand-made list would miss.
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
  EXPECT_EQ(run_name(p, {}, "quick"), "cc-ns6-k2-seed42-quick");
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


// A checkpoint taken by stopping at the first boundary, returned as its bytes.
std::string stopped_checkpoint(const fs::path& dir, const TrainParams& p) {
  const RunFolder run = RunFolder::create(dir, p);
  TrainHooks hooks;
  int boundaries = 0;
  hooks.should_stop = [&] { return ++boundaries == 3; };
  Trainer t(p);
  EXPECT_EQ(run.train(t, hooks), TrainStatus::interrupted);
  return read_file(dir / "checkpoint.bin");
}

// Writes `bytes` as the checkpoint with a correct CRC-32 in its last 4 bytes, as a damaged
// writer (or a hand edit) would: only the field checks can refuse it.
void write_with_checksum(const fs::path& path, std::string bytes) {
  const std::uint32_t crc = static_cast<std::uint32_t>(
      crc32(crc32(0, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size() - 4)));
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  write_file_atomic(path, bytes);
}

template <class T>
void poke(std::string& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

// Offsets after the magic (8) and the configuration digest (8): phase, attempt, episode,
// converged episode (ints), steps per episode, learning steps (long long).
constexpr std::size_t kPhase = 16, kAttempt = 20, kEpisode = 24, kStepsPerEpisode = 32;

struct Corruption {
  const char* name;
  std::function<void(std::string&)> apply;
  bool fix_checksum;  // false: the checksum alone must catch it
};

TEST(RunFolder, DamagedCheckpointsAreRefusedAndKept) {
  const TrainParams p = short_params(ArchKind::hive, 5, 0);
  const fs::path dir = fresh_dir("damaged");
  const std::string good = stopped_checkpoint(dir, p);
  ASSERT_GT(good.size(), 64u);
  const std::vector<Corruption> cases = {
      {"flipped byte", [](std::string& b) { b[b.size() / 2] ^= 0x10; }, false},
      {"truncated", [](std::string& b) { b.resize(b.size() - 9); }, false},
      {"empty", [](std::string& b) { b.clear(); }, false},
      {"phase", [](std::string& b) { poke<int>(b, kPhase, 7); }, true},
      {"episode INT_MAX", [](std::string& b) { poke<int>(b, kEpisode, std::numeric_limits<int>::max()); }, true},
      {"attempt 0", [](std::string& b) { poke<int>(b, kAttempt, 0); }, true},
      {"steps per episode -1", [](std::string& b) { poke<long long>(b, kStepsPerEpisode, -1); }, true},
      {"Q value inf", [](std::string& b) { poke<double>(b, b.size() - 12, std::numeric_limits<double>::infinity()); }, true},
      {"Q value NaN", [](std::string& b) { poke<double>(b, b.size() - 12, std::nan("")); }, true},
  };
  for (const auto& c : cases) {
    std::string bytes = good;
    c.apply(bytes);
    if (c.fix_checksum) write_with_checksum(dir / "checkpoint.bin", bytes);
    else write_file_atomic(dir / "checkpoint.bin", bytes);
    const std::string written = read_file(dir / "checkpoint.bin");
    try {
      RunFolder::open(dir, "--resume").resume();
      ADD_FAILURE() << c.name << ": resumed";
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find("checkpoint"), std::string::npos) << c.name << ": " << e.what();
    }
    ASSERT_TRUE(fs::exists(dir / "checkpoint.bin")) << c.name << ": a failed resume deleted the checkpoint";
    EXPECT_EQ(read_file(dir / "checkpoint.bin"), written) << c.name << ": a failed resume changed the checkpoint";
  }
  // And the good one, put back, still resumes: the cases above were refused for their damage.
  write_file_atomic(dir / "checkpoint.bin", good);
  EXPECT_NO_THROW(RunFolder::open(dir, "--resume").resume());
  fs::remove_all(dir);
}

TEST(RunFolder, StopInsideALongEpisodeResumesBitForBit) {
  TrainParams p = short_params(ArchKind::hive, 5, 0);
  p.steps_per_episode = 300001;  // ~30 ms an episode; a stop must not wait for its end
  p.max_episodes = 4;
  p.schedule.episodes = 4;
  p.max_attempts = 1;
  p.plateau.start = 3;
  p.plateau.window = 2;
  p.exploration_episodes = 2;
  p = resolve(p);
  const fs::path whole = fresh_dir("long_whole"), parts = fresh_dir("long_parts");
  {
    const RunFolder run = RunFolder::create(whole, p);
    Trainer t(p);
    ASSERT_EQ(run.train(t), TrainStatus::done);
  }
  const RunFolder run = RunFolder::create(parts, p);
  int polls = 0, episodes = 0;
  TrainHooks hooks;
  hooks.on_episode = [&](const EpisodeInfo&) { ++episodes; };
  hooks.should_stop = [&] { return ++polls == 3; };
  Trainer first(p);
  ASSERT_EQ(run.train(first, hooks), TrainStatus::interrupted);
  EXPECT_EQ(episodes, 0) << "the stop waited for the end of the first episode";
  EXPECT_GT(first.episode_progress(), 0);
  auto second = RunFolder::open(parts, "--resume").resume();
  EXPECT_EQ(second->episode_progress(), first.episode_progress());
  ASSERT_EQ(run.train(*second), TrainStatus::done);
  const auto w = folder_files(whole), r = folder_files(parts);
  ASSERT_EQ(w.size(), r.size());
  for (const auto& [file, bytes] : w) EXPECT_TRUE(r.count(file) && r.at(file) == bytes) << file << " differs after resume";
  fs::remove_all(whole);
  fs::remove_all(parts);
}

TEST(RunFolder, AnUnfinishedFolderSaysSoUntilItIsDone) {
  const TrainParams p = short_params(ArchKind::hive, 5, 0);
  const fs::path dir = fresh_dir("unfinished");
  const RunFolder created = RunFolder::create(dir, p);
  // Killed before its first checkpoint: the marker says there is nothing to continue.
  ASSERT_TRUE(fs::exists(dir / "INCOMPLETE"));
  EXPECT_NE(RunFolder::open(dir, "RUN").incomplete_message().find("train it again"), std::string::npos);
  TrainHooks hooks;
  hooks.should_stop = [] { return true; };
  Trainer t(p);
  ASSERT_EQ(created.train(t, hooks), TrainStatus::interrupted);
  EXPECT_TRUE(fs::exists(dir / "INCOMPLETE"));
  EXPECT_NE(RunFolder::open(dir, "RUN").incomplete_message().find("--resume"), std::string::npos);
  auto resumed = RunFolder::open(dir, "RUN").resume();
  ASSERT_EQ(created.train(*resumed), TrainStatus::done);
  EXPECT_FALSE(fs::exists(dir / "INCOMPLETE")) << "a complete run keeps no marker";
  EXPECT_TRUE(created.complete());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crawlerlab
