// `crawlerlab sweep` through the binary: the same tiny grid run four ways (--jobs 1, --jobs 2,
// mpirun -np 2, two shards then merge) gives byte-identical summaries and policies; a sweep
// killed at five points in turn and run again ends with the same results and no temporaries; two sweeps at
// once never train a run twice; a failing run is recorded and the others go on; common seeds
// train alike; bad grids exit 2 naming the field and write nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "io/atomic_file.h"
#include "store/sweep_grid.h"
#include "tests/cli/run_cli.h"

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;

// The protocol of tiny_training() (tests/cli/run_cli.h) as a grid's [training] table.
const char* const kTinyTraining =
    "[training]\nsteps_per_episode = 200\nschedule_episodes = 20\nplateau_start = 20\nmax_episodes = 30\n"
    "max_attempts = 1\nexploration_episodes = 5\nexploration_steps = 200\neval_steps = 2000\nbest_count = 3\n";

// 2 architectures x 2 Ns x 2 seeds.
const char* const kTinyGrid = "[sweep]\narch = [\"hive\", \"distributed\"]\nsuckers = [4, 5]\nseeds = 2\n";

// Runs of about half a second that checkpoint at every episode: a kill lands mid-run.
const char* const kSlowGrid =
    "[sweep]\narch = [\"hive\", \"distributed\"]\nsuckers = [5, 6, 7, 8]\n"
    "[training]\nsteps_per_episode = 2560\nschedule_episodes = 40\nplateau_start = 40\nmax_episodes = 60\n"
    "max_attempts = 1\nexploration_episodes = 10\nexploration_steps = 2560\neval_steps = 2000\nbest_count = 3\n"
    "checkpoint_seconds = 0\n";

// The folder name that grid `text` gives seed `index` of arch at Ns (store/run_naming.h's scheme,
// whose rule tests/sweep/sweep_grid_test.cpp checks).
std::string run_named(const std::string& text, ArchKind arch, int suckers, int index = 0) {
  for (const auto& r : parse_sweep_grid(text, "grid.toml").runs)
    if (r.params.arch == arch && r.params.crawler.suckers == suckers && r.seed_index == index) return r.name;
  ADD_FAILURE() << "no such run in the grid";
  return "";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path write_grid(const fs::path& dir, const std::string& text, const std::string& name = "grid.toml") {
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// A shell command's exit code and what it printed (stdout and stderr together).
CliResult run_shell(const std::string& cmd) {
  const fs::path log = fs::temp_directory_path() / ("crawlerlab_sweep_shell_" + std::to_string(::getpid()));
  const int status = std::system((cmd + " >" + log.string() + " 2>&1").c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(log);
  fs::remove(log);
  return r;
}

// summary.csv without its last two columns (wall_seconds, peak_memory_mb): what must not differ.
std::string results_of(const fs::path& sweep) {
  std::istringstream in(slurp(sweep / "summary.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const size_t last = line.rfind(','), before = line.rfind(',', last - 1);
    out += line.substr(0, before) + "\n";
  }
  return out;
}

// Every run's policies.csv, by run name.
std::map<std::string, std::string> policies_of(const fs::path& sweep) {
  std::map<std::string, std::string> p;
  for (const auto& e : fs::directory_iterator(sweep / "runs")) p[e.path().filename().string()] = slurp(e.path() / "policies.csv");
  return p;
}

// Fails the test unless `b` holds exactly the results of `a`.
void expect_same_results(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(results_of(a), results_of(b)) << a << " vs " << b;
  const auto pa = policies_of(a), pb = policies_of(b);
  EXPECT_EQ(pa.size(), pb.size());
  for (const auto& [name, text] : pa) {
    ASSERT_TRUE(pb.count(name)) << name << " missing in " << b;
    EXPECT_FALSE(text.empty()) << name;
    EXPECT_EQ(text, pb.at(name)) << name << ": policies.csv differs between " << a << " and " << b;
  }
}

int count_rows(const fs::path& sweep, const std::string& status) {
  std::istringstream in(slurp(sweep / "summary.csv"));
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.find("," + status + ",") != std::string::npos) ++n;
  return n;
}

// "N trained" from the last progress line of a sweep's stderr; -1 when absent.
int trained_in(const std::string& err) {
  int n = -1;
  const std::regex re("\\((\\d+) trained, (\\d+) already complete\\)");
  for (std::sregex_iterator it(err.begin(), err.end(), re), end; it != end; ++it) n = std::stoi((*it)[1]);
  return n;
}

// Starts `crawlerlab ARGS...` in the background, its output into `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    std::vector<char*> argv = {const_cast<char*>(CRAWLERLAB_EXE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(CRAWLERLAB_EXE, argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int count_files(const fs::path& dir, const std::string& name) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename() == name) ++n;
  return n;
}

std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) t.push_back(e.path().string());
  return t;
}

bool have_mpirun() { return CRAWLERLAB_SWEEP_MPI && std::system("command -v mpirun >/dev/null 2>&1") == 0; }

std::string mpirun() {
  // Open MPI refuses root without the flag; CI containers run as root.
  return std::string("mpirun -np 2 --oversubscribe") + (::geteuid() == 0 ? " --allow-run-as-root" : "");
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override { root_ = fresh_temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  fs::path root_;
};

TEST_F(SweepCli, JobsAndShardsGiveTheSameBytes) {
  const fs::path grid = write_grid(root_, std::string(kTinyGrid) + kTinyTraining);
  const std::string g = grid.string();

  CliResult r = run_cli("sweep " + g + " --out " + (root_ / "jobs1").string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(root_ / "jobs1", "done"), 8) << slurp(root_ / "jobs1" / "summary.csv");
  EXPECT_EQ(trained_in(r.err), 8) << r.err;

  r = run_cli("sweep " + g + " --out " + (root_ / "jobs2").string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_results(root_ / "jobs1", root_ / "jobs2");

  // Two shards, as two elements of a job array would run them, then merge.
  const std::string shards = (root_ / "shards").string();
  r = run_cli("sweep " + g + " --out " + shards + " --shard 0/2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int first = trained_in(r.err);
  EXPECT_FALSE(fs::exists(root_ / "shards" / "summary.csv")) << "not the last shard: no summary yet";
  r = run_cli("sweep merge " + shards);
  EXPECT_EQ(r.exit_code, 1) << "merge before every shard is done reports the missing runs";
  EXPECT_EQ(count_rows(root_ / "shards", "missing"), 8 - first);
  r = run_cli("sweep " + g + " --out " + shards + " --shard 1/2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(first + trained_in(r.err), 8);
  EXPECT_GE(first, 3) << "shards balanced by cost";
  EXPECT_LE(first, 5);
  r = run_cli("sweep merge " + shards);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_results(root_ / "jobs1", root_ / "shards");

}

TEST_F(SweepCli, MpiRanksGiveTheSameBytesAsJobs1) {
  if (!have_mpirun()) GTEST_SKIP() << "built without MPI (CRAWLERLAB_MPI) or no mpirun on PATH";
#ifdef CRAWLERLAB_SANITIZED
  // Open MPI's plugins leak and are dlclose()d before LeakSanitizer reports, so their frames
  // have no module a suppression could name: the MPI run is the Release suite's.
  GTEST_SKIP() << "Open MPI under LeakSanitizer: its unloaded plugins' leaks cannot be suppressed by name";
#endif
  const fs::path grid = write_grid(root_, std::string(kTinyGrid) + kTinyTraining);
  const std::string g = grid.string();
  CliResult r = run_cli("sweep " + g + " --out " + (root_ / "jobs1").string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path mpi = root_ / "mpi";
  r = run_shell(mpirun() + " " + CRAWLERLAB_EXE + " sweep " + g + " --out " + mpi.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_results(root_ / "jobs1", mpi);
  // Both ranks trained: their pids are in the status files.
  std::set<std::string> pids;
  const std::regex re("\"pid\": (\\d+)");
  for (const auto& e : fs::directory_iterator(mpi / "status")) {
    std::smatch m;
    const std::string s = slurp(e.path());
    if (std::regex_search(s, m, re)) pids.insert(m[1]);
  }
  EXPECT_EQ(pids.size(), 2u) << "each of the 2 ranks trains runs";
}

TEST_F(SweepCli, KilledMidRunThenRerunGivesTheSameResultsAndNoTemporaries) {
  const fs::path grid = write_grid(root_, kSlowGrid);
  const fs::path ref = root_ / "ref", killed = root_ / "killed";
  CliResult r = run_cli("sweep " + grid.string() + " --out " + ref.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // Up to five kills in turn, each of the invocation that resumed the last: the first mid-run
  // before any run is complete, each later one once more runs are complete than at the kill
  // before. Two jobs can finish within one poll, so a kill may find two more complete: the
  // kills stop while two runs are left, so that the last one still leaves work to resume.
  const int runs = 8;
  int complete = 0, kills = 0;
  for (int kill = 0; kill < 5 && complete < runs - 2; ++kill, ++kills) {
    const int before = complete;
    const pid_t pid = spawn({"sweep", grid.string(), "--out", killed.string(), "--jobs", "2"}, root_ / "killed.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    bool reached = false;
    while (!reached && std::chrono::steady_clock::now() < deadline) {
      complete = count_files(killed / "runs", "summary.json");
      reached = kill == 0 ? count_files(killed / "runs", "checkpoint.bin") > 0 : complete > before;
      if (!reached) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(pid, SIGKILL);
    wait_exit(pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // its children die with it (PR_SET_PDEATHSIG)
    ASSERT_TRUE(reached) << "kill " << kill << ": " << slurp(root_ / "killed.log");
    complete = count_files(killed / "runs", "summary.json");
    ASSERT_LT(complete, runs) << "kill " << kill << " came too late to test anything";
    EXPECT_FALSE(fs::exists(killed / "summary.csv"));
  }
  EXPECT_GE(kills, 3) << "too few kills landed mid-sweep";
  // What a kill in the middle of a write leaves (AtomicFile's temporary name), planted so that
  // the check below does not depend on where this kill happened to land.
  // Only where the run's marker is: it is written before any checkpoint, and a kill can land
  // between a fresh folder's lock file and its marker.
  for (const auto& e : fs::directory_iterator(killed / "runs"))
    if (fs::exists(e.path() / ".crawlerlab-run") && !fs::exists(e.path() / "summary.json"))
      std::ofstream(e.path() / ".checkpoint.bin.tmp999999-0") << "partial";
  std::ofstream(killed / "status" / ("." + run_named(kSlowGrid, ArchKind::hive, 7) + ".json.tmp999999-0")) << "partial";
  // A kill between a run's summary.json and its status file: the run is complete all the same.
  for (const auto& e : fs::directory_iterator(killed / "runs"))
    if (fs::exists(e.path() / "summary.json")) {
      fs::remove(killed / "status" / (e.path().filename().string() + ".json"));
      break;
    }

  r = run_cli("sweep " + grid.string() + " --out " + killed.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(trained_in(r.err), runs) << "complete runs are skipped: " << r.err;
  expect_same_results(ref, killed);
  EXPECT_EQ(count_files(killed / "runs", "checkpoint.bin"), 0);
  EXPECT_EQ(temporaries(killed), std::vector<std::string>{});

  // A finished sweep only rewrites its summary.
  const std::string hive5 = run_named(kSlowGrid, ArchKind::hive, 5);
  const auto before = fs::last_write_time(killed / "runs" / hive5 / "policies.csv");
  r = run_cli("sweep " + grid.string() + " --out " + killed.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(trained_in(r.err), 0) << r.err;
  EXPECT_EQ(fs::last_write_time(killed / "runs" / hive5 / "policies.csv"), before);
  expect_same_results(ref, killed);
}

// Eight seeds of each architecture that trains in lanes at Ns = 6, one lane batch each: hive,
// distributed, and cc and cc-hive with one sucker per centre (centers is a field of these two
// alone).
const char* const kLaneGrid =
    "[sweep]\narch = [\"hive\", \"distributed\", \"cc\", \"cc-hive\"]\nsuckers = 6\ncenters = 6\nseeds = 8\n";

// summary.json without what measures time or memory: the rest must not depend on the lanes.
std::string summary_results(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(slurp(file));
  const std::function<void(nlohmann::json&)> strip = [&](nlohmann::json& v) {
    if (!v.is_object() && !v.is_array()) return;
    if (v.is_object())
      for (auto it = v.begin(); it != v.end();) {
        const std::string& k = it.key();
        if (k.find("second") != std::string::npos || k == "peak_rss_bytes") it = v.erase(it);
        else strip(*it++);
      }
    else
      for (auto& e : v) strip(e);
  };
  strip(j);
  return j.dump(1);
}

// Fails unless every file of every run of sweep `b` is the same bytes as in `a` (summary.json
// without its times and memory), and at least `least` files were compared.
void expect_same_run_files(const fs::path& a, const fs::path& b, int least) {
  int files = 0;
  for (const auto& run : fs::directory_iterator(a / "runs")) {
    const fs::path other = b / "runs" / run.path().filename();
    ASSERT_TRUE(fs::is_directory(other)) << other;
    std::set<std::string> here, there;
    for (const auto& f : fs::directory_iterator(run.path())) here.insert(f.path().filename().string());
    for (const auto& f : fs::directory_iterator(other)) there.insert(f.path().filename().string());
    EXPECT_EQ(here, there) << run.path().filename();
    for (const auto& name : here) {
      if (name == ".lock") continue;
      ++files;
      if (name == "summary.json") {
        EXPECT_EQ(summary_results(run.path() / name), summary_results(other / name)) << run.path().filename() << "/" << name;
      } else {
        EXPECT_EQ(slurp(run.path() / name), slurp(other / name)) << run.path().filename() << "/" << name << " differs";
      }
    }
  }
  EXPECT_GE(files, least) << "every run's files compared";
}

// Eight seeds of each architecture with keyed tables at Ns = 6: central, and cc and cc-hive
// with centres of three suckers.
const char* const kKeyedLaneGrid = "[sweep]\narch = [\"central\", \"cc\", \"cc-hive\"]\nsuckers = 6\ncenters = 2\nseeds = 8\n";

// The number of runs each process trained, by process id, from a sweep's status files.
std::map<std::string, int> runs_per_process(const fs::path& sweep) {
  std::map<std::string, int> per_pid;
  const std::regex re("\"pid\": (\\d+)");
  for (const auto& e : fs::directory_iterator(sweep / "status")) {
    std::smatch m;
    const std::string st = slurp(e.path());
    if (std::regex_search(st, m, re)) ++per_pid[m[1]];
  }
  return per_pid;
}

TEST_F(SweepCli, SeedsInLanesGiveTheSameFilesAsAlone) {
  const fs::path grid = write_grid(root_, std::string(kLaneGrid) + kTinyTraining);
  CliResult r = run_cli("sweep " + grid.string() + " --out " + (root_ / "alone").string() + " --lanes 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("sweep " + grid.string() + " --out " + (root_ / "lanes").string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(root_ / "lanes", "done"), 32);
  expect_same_results(root_ / "alone", root_ / "lanes");
  expect_same_run_files(root_ / "alone", root_ / "lanes", 32 * 9);
  // Each batch of eight trained in one process: its runs record that process's id.
  const auto per_pid = runs_per_process(root_ / "lanes");
  EXPECT_EQ(per_pid.size(), 4u) << "four processes, one a batch";
  for (const auto& [pid, n] : per_pid) EXPECT_EQ(n, 8) << "process " << pid;

  r = run_cli("sweep " + grid.string() + " --out " + (root_ / "bad").string() + " --lanes 9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--lanes: must be in 1..8"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "bad"));
}

TEST_F(SweepCli, SeedsWithKeyedTablesInLanesGiveTheSameFilesAsAlone) {
  const fs::path grid = write_grid(root_, std::string(kKeyedLaneGrid) + kTinyTraining);
  CliResult r = run_cli("sweep " + grid.string() + " --out " + (root_ / "alone").string() + " --lanes 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One job: each point's eight seeds in one batch, one a process.
  r = run_cli("sweep " + grid.string() + " --out " + (root_ / "lanes").string() + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(root_ / "lanes", "done"), 24);
  expect_same_results(root_ / "alone", root_ / "lanes");
  expect_same_run_files(root_ / "alone", root_ / "lanes", 24 * 9);
  const auto batched = runs_per_process(root_ / "lanes");
  EXPECT_EQ(batched.size(), 3u) << "three processes, one a batch";
  for (const auto& [pid, n] : batched) EXPECT_EQ(n, 8) << "process " << pid;
  // Two jobs and three batches: each run alone keeps both busy. The same files.
  r = run_cli("sweep " + grid.string() + " --out " + (root_ / "two").string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_run_files(root_ / "alone", root_ / "two", 24 * 9);
  EXPECT_EQ(runs_per_process(root_ / "two").size(), 24u) << "every run in a process of its own";
}

// Under MPI, rank 0 hands out the same batches: each trains in lanes on one rank.
TEST_F(SweepCli, SeedsInLanesOverMpiGiveTheSameFilesAsAlone) {
  if (!have_mpirun()) GTEST_SKIP() << "built without MPI (CRAWLERLAB_MPI) or no mpirun on PATH";
#ifdef CRAWLERLAB_SANITIZED
  GTEST_SKIP() << "Open MPI under LeakSanitizer: its unloaded plugins' leaks cannot be suppressed by name";
#endif
  const fs::path grid = write_grid(root_, std::string(kLaneGrid) + kTinyTraining);
  CliResult r = run_cli("sweep " + grid.string() + " --out " + (root_ / "alone").string() + " --lanes 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path mpi = root_ / "mpi";
  r = run_shell(mpirun() + " " + CRAWLERLAB_EXE + " sweep " + grid.string() + " --out " + mpi.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_rows(mpi, "done"), 32);
  expect_same_results(root_ / "alone", mpi);
  expect_same_run_files(root_ / "alone", mpi, 32 * 9);
  // Each batch's eight runs in one rank's process.
  std::map<std::string, std::set<std::string>> pids_of;  // architecture => its runs' process ids
  const std::regex re("\"pid\": (\\d+)");
  for (const auto& e : fs::directory_iterator(mpi / "status")) {
    std::smatch m;
    const std::string st = slurp(e.path());
    ASSERT_TRUE(std::regex_search(st, m, re)) << e.path();
    const std::string name = e.path().filename().string();
    pids_of[name.substr(0, name.find("-ns"))].insert(m[1]);
  }
  ASSERT_EQ(pids_of.size(), 4u);
  for (const auto& [arch, pids] : pids_of) EXPECT_EQ(pids.size(), 1u) << arch << ": its eight seeds in one process";
}

// The most rows of learning_curve.csv (written with each checkpoint) among a sweep's runs.
int most_curve_rows(const fs::path& sweep) {
  int most = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(sweep / "runs", ec)) {
    std::istringstream in(slurp(e.path() / "learning_curve.csv"));
    int rows = -1;
    for (std::string line; std::getline(in, line);) ++rows;
    most = std::max(most, rows);
  }
  return most;
}

// Eight seeds of `arch` on `suckers` whose episodes (100 CPG re-synchronisations) checkpoint
// at every end, killed twice mid-training, then run again to the end.
void expect_killed_lane_sweep_resumes(const fs::path& root, const std::string& arch, int suckers) {
  SCOPED_TRACE(arch);
  const std::string text = "[sweep]\narch = \"" + arch + "\"\nsuckers = " + std::to_string(suckers) + "\nseeds = 8\n" +
                           "[training]\nsteps_per_episode = 25600\nschedule_episodes = 40\nplateau_start = 40\n"
                           "max_episodes = 60\nmax_attempts = 1\nexploration_episodes = 10\nexploration_steps = 2560\n"
                           "eval_steps = 2000\nbest_count = 3\ncheckpoint_seconds = 0\n";
  const fs::path dir = root / arch;
  fs::create_directories(dir);
  const fs::path grid = write_grid(dir, text);
  const fs::path ref = dir / "ref", killed = dir / "killed";
  CliResult r = run_cli("sweep " + grid.string() + " --out " + ref.string() + " --lanes 1 --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const int rows : {10, 30}) {
    const pid_t pid = spawn({"sweep", grid.string(), "--out", killed.string()}, dir / "killed.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (most_curve_rows(killed) < rows && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ::kill(pid, SIGKILL);
    wait_exit(pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // its children die with it
    ASSERT_GE(most_curve_rows(killed), rows) << slurp(dir / "killed.log");
    ASSERT_EQ(count_files(killed / "runs", "summary.json"), 0) << "the kill at " << rows << " rows came too late";
    EXPECT_EQ(count_files(killed / "runs", "checkpoint.bin"), 8);
  }
  r = run_cli("sweep " + grid.string() + " --out " + killed.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(trained_in(r.err), 8) << r.err;
  expect_same_results(ref, killed);
  expect_same_run_files(ref, killed, 8 * 9);
  EXPECT_EQ(count_files(killed / "runs", "checkpoint.bin"), 0);
}

TEST_F(SweepCli, ALaneSweepKilledAndRunAgainGivesTheSameFiles) {
  expect_killed_lane_sweep_resumes(root_, "hive", 12);
  expect_killed_lane_sweep_resumes(root_, "central", 8);
}

TEST_F(SweepCli, TwoSweepsAtOnceNeverTrainARunTwice) {
  const fs::path grid = write_grid(root_, kSlowGrid), dir = root_ / "shared";
  const pid_t a = spawn({"sweep", grid.string(), "--out", dir.string()}, root_ / "a.log");
  const pid_t b = spawn({"sweep", grid.string(), "--out", dir.string()}, root_ / "b.log");
  EXPECT_EQ(wait_exit(a), 0) << slurp(root_ / "a.log");
  EXPECT_EQ(wait_exit(b), 0) << slurp(root_ / "b.log");
  const int ta = trained_in(slurp(root_ / "a.log")), tb = trained_in(slurp(root_ / "b.log"));
  EXPECT_EQ(ta + tb, 8) << "a trained " << ta << ", b trained " << tb;
  EXPECT_GT(ta, 0) << "the two sweeps overlapped (else the locks were not tested)";
  EXPECT_GT(tb, 0) << "the two sweeps overlapped (else the locks were not tested)";
  EXPECT_EQ(count_rows(dir, "done"), 8);
}

TEST_F(SweepCli, AFailingRunIsRecordedAndTheOthersGoOn) {
  const std::string text = std::string("[sweep]\narch = [\"central\", \"hive\"]\nsuckers = 12\n") + kTinyTraining +
                           "max_table_gb = 0.00001\n";
  const fs::path grid = write_grid(root_, text);
  const fs::path dir = root_ / "out";
  const std::string central = run_named(text, ArchKind::central, 12), hive = run_named(text, ArchKind::hive, 12);
  const CliResult r = run_cli("sweep " + grid.string() + " --out " + dir.string() + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(central + " failed"), std::string::npos) << r.err;
  const std::string csv = slurp(dir / "summary.csv");
  EXPECT_NE(csv.find(central + ",failed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("max_table_gb"), std::string::npos) << csv;
  EXPECT_NE(csv.find(hive + ",done,"), std::string::npos) << csv;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["runs_failed"], 1);
  EXPECT_EQ(j["runs_done"], 1);
}

TEST_F(SweepCli, AChoiceAxisIsWrittenByName) {
  const std::string text =
      std::string("[sweep]\narch = \"cc\"\ncenters = 2\nsuckers = 4\ninit = [\"shared\", \"independent\"]\n") +
      kTinyTraining;
  const fs::path grid = write_grid(root_, text);
  const fs::path dir = root_ / "out";
  const CliResult r = run_cli("sweep " + grid.string() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_FALSE(j.contains("common_seeds")) << "a grid without common_seeds writes no such key";
  std::set<std::string> inits;
  for (const auto& run : j.at("runs")) inits.insert(run.at("values").at("init").get<std::string>());
  EXPECT_EQ(inits, (std::set<std::string>{"shared", "independent"}));
  const std::string csv = slurp(dir / "summary.csv");
  EXPECT_NE(csv.find(",independent,"), std::string::npos) << csv;
}

// The training rows of a learning_curve.csv: what two runs that differ only in their
// exploration must share.
std::string training_rows(const fs::path& run) {
  std::istringstream in(slurp(run / "learning_curve.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("training,", 0) == 0) out += line + "\n";
  return out;
}

TEST_F(SweepCli, CommonSeedsTrainAlikeAndTheSummaryShowsWhatTrainingLearned) {
  const std::string text = std::string("[sweep]\narch = \"distributed\"\nsuckers = 5\nexploration_alpha = [0.005, 0.001]\n"
                                       "seeds = 2\ncommon_seeds = [\"exploration_alpha\"]\n") + kTinyTraining;
  const fs::path grid = write_grid(root_, text);
  const fs::path dir = root_ / "out";
  const CliResult r = run_cli("sweep " + grid.string() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SweepGrid g = parse_sweep_grid(text, "grid.toml");
  ASSERT_EQ(g.runs.size(), 4u);
  for (int s = 0; s < 2; ++s) {
    std::vector<fs::path> pair;
    for (const auto& run : g.runs)
      if (run.seed_index == s) pair.push_back(dir / "runs" / run.name);
    ASSERT_EQ(pair.size(), 2u);
    EXPECT_NE(pair[0], pair[1]);
    EXPECT_FALSE(training_rows(pair[0]).empty());
    EXPECT_EQ(training_rows(pair[0]), training_rows(pair[1])) << "seed index " << s;
    EXPECT_EQ(slurp(pair[0] / "training_policy.json"), slurp(pair[1] / "training_policy.json")) << "seed index " << s;
  }
  const auto doc = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(doc.at("common_seeds"), nlohmann::json::array({"exploration_alpha"}));
  // summary.csv's new columns hold each run's own summary.json values.
  std::istringstream in(slurp(dir / "summary.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto at = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  const auto velocity_col = at("training_policy_velocity"), collapse_col = at("collapse_episode"), name_col = at("name");
  ASSERT_LT(static_cast<size_t>(velocity_col), header.size());
  ASSERT_LT(static_cast<size_t>(collapse_col), header.size());
  int rows = 0;
  for (std::string row; std::getline(in, row); ++rows) {
    std::vector<std::string> f;
    for (std::istringstream c(row + ","); std::getline(c, line, ',');) f.push_back(line);
    const auto sum = nlohmann::json::parse(slurp(dir / "runs" / f[static_cast<size_t>(name_col)] / "summary.json"));
    EXPECT_EQ(std::stod(f[static_cast<size_t>(velocity_col)]), sum.at("training_policy_velocity").get<double>()) << row;
    const std::string collapse = f[static_cast<size_t>(collapse_col)];
    if (sum.at("collapse_episode").is_null()) EXPECT_EQ(collapse, "") << row;
    else EXPECT_EQ(collapse, std::to_string(sum.at("collapse_episode").get<int>())) << row;
  }
  EXPECT_EQ(rows, 4);
}

TEST_F(SweepCli, BadGridsExit2NamingTheFieldAndWriteNothing) {
  const std::pair<std::string, std::string> cases[] = {
      {"[sweep]\narch = \"hive\"\nsuckerz = [4, 5]\n", "sweep.suckerz"},
      {"[sweep]\narch = \"hive\"\n[training]\nmax_episodes = [10, 20]\n", "training.max_episodes"},
      {"[sweep]\narch = \"cc\"\ncenters = 4\nsuckers = [6, 8]\n", "sweep.centers"},
      {"[sweep]\narch = []\n", "sweep.arch"},
      {"[sweep]\narch = \"hive\"\nseeds = 0\n", "sweep.seeds"},
  };
  for (const auto& [text, field] : cases) {
    const fs::path grid = write_grid(root_, text), out = root_ / "never";
    const CliResult r = run_cli("sweep " + grid.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << text << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << "expected " << field << " in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << text;
  }
  const fs::path grid = write_grid(root_, kTinyGrid);
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {" --shard 2/2", "--shard"}, {" --shard x", "--shard"}, {" --jobs 0", "--jobs"}}) {
    const CliResult r = run_cli("sweep " + grid.string() + " --out " + (root_ / "never").string() + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(root_ / "never"));
  }
  EXPECT_EQ(run_cli("sweep merge " + (root_ / "nothing").string()).exit_code, 2);
}

TEST_F(SweepCli, SlurmJobArrayOnALocalSlurmGivesTheSameBytes) {
  // A real single-node Slurm (munged, slurmctld, slurmd started by the script, as root) runs
  // scripts/slurm/sweep.sbatch as a job array of two shards. The script skips (exit 77) within
  // 30 s where the daemons, the node or the job do not come up; 300 s bound the whole.
  const fs::path grid = write_grid(root_, std::string(kTinyGrid) + kTinyTraining);
  const fs::path slurm = root_ / "slurm";
  const CliResult r = run_shell(std::string("timeout -k 5 300 bash ") + CRAWLERLAB_SOURCE_DIR +
                                "/scripts/slurm/local-slurm.sh " + CRAWLERLAB_EXE + " " + grid.string() + " " +
                                slurm.string() + " 2");
  if (r.exit_code == 77) {
    const std::size_t at = r.err.rfind("SKIP:");
    GTEST_SKIP() << (at == std::string::npos ? r.err : r.err.substr(at));
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The last array element to finish wrote the summary.
  ASSERT_TRUE(fs::exists(slurm / "summary.csv")) << r.err;
  const CliResult ref = run_cli("sweep " + grid.string() + " --out " + (root_ / "jobs1").string());
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  expect_same_results(root_ / "jobs1", slurm);
}

}  // namespace
}  // namespace crawlerlab::testing
