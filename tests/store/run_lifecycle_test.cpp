// The one lifecycle of a run folder (HeldRun, inspect_run): each kind of path is given exactly
// one state, each use takes only its states and refuses the rest before writing anything, a
// folder another process holds is busy (with that process's id), and discard() removes only
// what the command made.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "io/atomic_file.h"
#include "io/file_lock.h"
#include "store/folder_kind.h"
#include "store/run_folder.h"
#include "tests/learning/short_protocol.h"

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("crawlerlab_lifecycle_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TrainParams tiny() {
  TrainParams p = testing::short_protocol(ArchKind::hive, 5, 1);
  return p;
}

// Every entry below `dir` (links by their target), to check that a refusal changed nothing.
std::map<std::string, std::string> listing(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const auto st = fs::symlink_status(it->path());
    const std::string rel = it->path().lexically_relative(dir).string();
    if (st.type() == fs::file_type::symlink) m[rel] = "-> " + fs::read_symlink(it->path()).string();
    else if (st.type() == fs::file_type::directory) m[rel] = "<dir>";
    else m[rel] = read_file(it->path());
  }
  return m;
}

// A run of `p` trained to its end in `dir`.
void complete_run(const fs::path& dir, const TrainParams& p) {
  const HeldRun h = HeldRun::hold(dir, &p, RunUse::start, "--out");
  auto t = h.trainer();
  ASSERT_EQ(h.folder().train(*t), TrainStatus::done);
}

TEST(RunLifecycle, EachKindOfPathHasOneState) {
  const fs::path d = scratch("states");
  const TrainParams p = tiny();
  EXPECT_EQ(inspect_run(d / "nothing", &p).state, RunState::fresh);
  fs::create_directory(d / "empty");
  EXPECT_EQ(inspect_run(d / "empty", &p).state, RunState::fresh);
  std::ofstream(d / "afile") << "x";
  EXPECT_EQ(inspect_run(d / "afile", &p).state, RunState::other_kind);
  fs::create_symlink("nowhere", d / "dangling");
  EXPECT_EQ(inspect_run(d / "dangling", &p).state, RunState::other_kind);
  fs::create_symlink(d / "empty", d / "alink");
  EXPECT_EQ(inspect_run(d / "alink", &p).state, RunState::other_kind) << "a link to a folder is not followed";
  fs::create_directory(d / "notes");
  std::ofstream(d / "notes" / "notes.txt") << "mine";
  EXPECT_EQ(inspect_run(d / "notes", &p).state, RunState::other_kind);
  fs::create_directories(d / "sweep" / "runs");
  std::ofstream(d / "sweep" / "grid.toml") << "[sweep]\n";
  const RunInspection sweep = inspect_run(d / "sweep", &p);
  EXPECT_EQ(sweep.state, RunState::other_kind);
  EXPECT_NE(sweep.detail.find("sweep"), std::string::npos) << sweep.detail;

  {
    // Unstarted: the folder hold() makes holds the marker, INCOMPLETE and config.toml alone.
    const HeldRun h = HeldRun::hold(d / "run", &p, RunUse::start, "--out");
    EXPECT_EQ(h.state(), RunState::fresh);
    EXPECT_TRUE(fs::exists(d / "run" / kRunMarker));
    EXPECT_EQ(folder_kind(d / "run").kind, FolderKind::run);
  }
  EXPECT_EQ(inspect_run(d / "run", &p).state, RunState::unstarted);
  TrainParams other = p;
  other.steps_per_episode += 1;
  const RunInspection differs = inspect_run(d / "run", &other);
  EXPECT_EQ(differs.state, RunState::other_config);
  EXPECT_NE(differs.detail.find("training.steps_per_episode"), std::string::npos) << differs.detail;

  complete_run(d / "done", p);
  EXPECT_EQ(inspect_run(d / "done", &p).state, RunState::complete);
  EXPECT_EQ(inspect_run(d / "done", nullptr).state, RunState::complete);
  fs::remove_all(d);
}

TEST(RunLifecycle, EveryUseRefusesWhatItDoesNotTakeAndWritesNothing) {
  const fs::path d = scratch("refusals");
  const TrainParams p = tiny();
  complete_run(d / "done", p);
  std::ofstream(d / "afile") << "x";
  fs::create_symlink("nowhere", d / "dangling");
  fs::create_symlink("loop", d / "loop");
  fs::create_directory(d / "notes");
  std::ofstream(d / "notes" / "notes.txt") << "mine";
  const auto before = listing(d);
  for (const char* name : {"done", "afile", "dangling", "loop", "notes"})
    EXPECT_THROW(HeldRun::hold(d / name, &p, RunUse::start, "--out"), InputError) << name;
  for (const char* name : {"done", "afile", "dangling", "loop", "notes", "missing"})
    EXPECT_THROW(HeldRun::hold(d / name, nullptr, RunUse::resume, "--resume"), InputError) << name;
  TrainParams other = p;
  other.seed += 1;
  for (const char* name : {"done", "afile", "dangling", "notes"})
    EXPECT_THROW(HeldRun::hold(d / name, &other, RunUse::carry_on, "sweep"), InputError) << name;
  EXPECT_THROW(HeldRun::hold(d / "dangling" / "x", &p, RunUse::start, "--out"), InputError) << "a dangling link as a parent";
  try {
    HeldRun::hold(d / "done", &other, RunUse::carry_on, "sweep");
    ADD_FAILURE() << "a run of another configuration was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("training.seed"), std::string::npos) << e.what();
  }
  EXPECT_EQ(listing(d), before) << "a refusal changed the folder";
  // The complete run is taken by carry_on, and then nothing is to be done.
  EXPECT_EQ(HeldRun::hold(d / "done", &p, RunUse::carry_on, "sweep").state(), RunState::complete);
  fs::remove_all(d);
}

TEST(RunLifecycle, AFolderKilledWhileItsMarkerWasWrittenIsFresh) {
  const fs::path d = scratch("marker");
  const TrainParams p = tiny();
  // What a kill inside write_marker leaves: the lock and the marker's temporary.
  fs::create_directories(d / "run");
  std::ofstream(d / "run" / ".lock") << "";
  std::ofstream(d / "run" / "..crawlerlab-run.tmp4242-1") << "CrawlerLab: this folder";
  EXPECT_EQ(folder_kind(d / "run").kind, FolderKind::empty);
  EXPECT_EQ(inspect_run(d / "run", &p).state, RunState::fresh);
  {
    const HeldRun h = HeldRun::hold(d / "run", &p, RunUse::carry_on, "sweep");
    EXPECT_EQ(h.state(), RunState::fresh);
  }
  EXPECT_FALSE(fs::exists(d / "run" / "..crawlerlab-run.tmp4242-1"));
  EXPECT_EQ(folder_kind(d / "run").kind, FolderKind::run);
  // Another file beside it is still the user's: the folder is refused.
  fs::create_directories(d / "notes");
  std::ofstream(d / "notes" / "..crawlerlab-run.tmp4242-1") << "x";
  std::ofstream(d / "notes" / "notes.txt") << "mine";
  EXPECT_EQ(folder_kind(d / "notes").kind, FolderKind::foreign);
  EXPECT_THROW(HeldRun::hold(d / "notes", &p, RunUse::carry_on, "sweep"), InputError);
  fs::remove_all(d);
}

TEST(RunLifecycle, ARunMadeAndFinishedWhileItIsReadIsNeverAnotherKindOfFolder) {
  // Another process makes runs and finishes them, in a run's order (the marker, INCOMPLETE,
  // config.toml, a checkpoint, then summary.json, and the checkpoint and INCOMPLETE go), while
  // folder_kind reads the one it is making. Whatever moment each read falls on, the folder is
  // missing, empty or a run: never a folder of other files, which a second train would refuse
  // as the user's instead of saying it is busy.
  const fs::path d = scratch("racing");
  std::atomic<int> current{0};
  std::atomic<bool> done{false};
  std::thread maker([&] {
    const auto touch = [](const fs::path& f) { std::ofstream(f) << "x"; };
    for (int i = 0; i < 2000; ++i) {
      const fs::path r = d / ("run" + std::to_string(i));
      fs::create_directories(r);
      current = i;
      for (const char* f : {kRunMarker, "INCOMPLETE", "config.toml", "checkpoint.bin", "summary.json"}) touch(r / f);
      fs::remove(r / "checkpoint.bin");
      fs::remove(r / "INCOMPLETE");
    }
    done = true;
  });
  int reads = 0, runs = 0, others = 0;
  std::string other;
  while (!done) {
    const FolderInfo f = folder_kind(d / ("run" + std::to_string(current.load())));
    ++reads;
    runs += f.kind == FolderKind::run;
    if (f.kind != FolderKind::missing && f.kind != FolderKind::empty && f.kind != FolderKind::run) {
      ++others;
      other = describe(f);
    }
  }
  maker.join();
  EXPECT_EQ(other, "") << others << " of " << reads << " reads";
  EXPECT_GT(runs, 0);
  fs::remove_all(d);
}

TEST(RunLifecycle, ACompleteRunKilledBeforeItsCheckpointWentIsTidiedWhenTaken) {
  const fs::path d = scratch("tidy");
  const TrainParams p = tiny();
  complete_run(d / "done", p);
  // What a kill between summary.json and the removals that follow it leaves.
  std::ofstream(d / "done" / "checkpoint.bin") << "the last checkpoint";
  std::ofstream(d / "done" / "INCOMPLETE") << "marker";
  const auto before = listing(d);
  EXPECT_THROW(HeldRun::hold(d / "done", &p, RunUse::start, "--out"), InputError);
  EXPECT_THROW(HeldRun::hold(d / "done", nullptr, RunUse::resume, "--resume"), InputError);
  EXPECT_EQ(listing(d), before) << "a refusal changed the folder";
  EXPECT_EQ(HeldRun::hold(d / "done", &p, RunUse::carry_on, "sweep").state(), RunState::complete);
  EXPECT_FALSE(fs::exists(d / "done" / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(d / "done" / "INCOMPLETE"));
  EXPECT_TRUE(fs::exists(d / "done" / "summary.json"));
  EXPECT_TRUE(fs::exists(d / "done" / "policies.csv"));
  fs::remove_all(d);
}

TEST(RunLifecycle, AFolderAnotherProcessHoldsIsBusyWithItsPid) {
  const fs::path d = scratch("busy");
  const TrainParams p = tiny();
  fs::create_directory(d / "run");
  int ready[2], release[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(release), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    FileLock lock(d / "run" / kLockFile, false);
    char c = lock.locked() ? 'y' : 'n';
    (void)!::write(ready[1], &c, 1);
    (void)!::read(release[0], &c, 1);
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  const RunInspection in = inspect_run(d / "run", &p);
  EXPECT_EQ(in.state, RunState::busy);
  EXPECT_EQ(in.holder, child);
  for (RunUse use : {RunUse::start, RunUse::carry_on}) {
    try {
      HeldRun::hold(d / "run", &p, use, "--out");
      ADD_FAILURE() << "a held folder was taken";
    } catch (const RunBusy& e) {
      EXPECT_EQ(e.holder(), child);
      EXPECT_NE(std::string(e.what()).find("--out"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::to_string(child)), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(d / "run" / "config.toml")) << "a busy folder was written";
  ::write(release[1], "x", 1);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(inspect_run(d / "run", &p).state, RunState::fresh) << "the lock dies with its process";
  fs::remove_all(d);
}

TEST(RunLifecycle, DiscardRemovesWhatTheCommandMadeAndNothingElse) {
  const fs::path d = scratch("discard");
  const TrainParams p = tiny();
  {
    const HeldRun h = HeldRun::hold(d / "a" / "b" / "run", &p, RunUse::start, "--out");
    h.discard();
  }
  EXPECT_FALSE(fs::exists(d / "a")) << "the folders it made go";
  fs::create_directory(d / "mine");
  {
    const HeldRun h = HeldRun::hold(d / "mine", &p, RunUse::start, "--out");
    h.discard();
  }
  EXPECT_TRUE(fs::is_directory(d / "mine")) << "a folder that was there stays";
  EXPECT_TRUE(fs::is_empty(d / "mine"));
  // An unstarted run's files go when it starts again; a file of the user's beside them stays.
  { const HeldRun h = HeldRun::hold(d / "again", &p, RunUse::start, "--out"); }
  std::ofstream(d / "again" / "notes.txt") << "mine";
  {
    const HeldRun h = HeldRun::hold(d / "again", &p, RunUse::start, "--out");
    EXPECT_EQ(h.state(), RunState::unstarted);
    h.discard();
  }
  EXPECT_TRUE(fs::exists(d / "again" / "notes.txt"));
  EXPECT_FALSE(fs::exists(d / "again" / "config.toml"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace crawlerlab
