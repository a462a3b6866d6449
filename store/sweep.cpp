#include "store/sweep.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/clock.h"
#include "io/csv.h"
#include "io/file_lock.h"
#include "store/config_toml.h"
#include "store/folder_kind.h"
#include "store/run_folder.h"

namespace crawlerlab {

namespace fs = std::filesystem;

namespace {

fs::path run_dir(const fs::path& dir, const SweepRun& r) { return dir / "runs" / r.name; }
fs::path status_path(const fs::path& dir, const SweepRun& r) { return dir / "status" / (r.name + ".json"); }
// The lock of the sweep's own files (grid.toml, the summaries); each run has its own inside it.
fs::path sweep_lock_path(const fs::path& dir) { return dir / kLockFile; }

// Removes what killed writers left in `dir`: AtomicFile temporaries ".NAME.tmp<pid>-<n>" whose
// NAME starts with `prefix`. Only called under the lock of whatever writes there.
void remove_temporaries(const fs::path& dir, const std::string& prefix = "") {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.size() > 1 && f[0] == '.' && f.compare(1, prefix.size(), prefix) == 0 && f.find(".tmp", 1 + prefix.size()) != std::string::npos)
      fs::remove(e.path(), ec);
  }
}

// The peak resident memory of this process is reset where the kernel allows (Linux >= 4.0), so
// that a process which trains several runs reports each run's own peak.
void reset_peak_memory() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

// VmHWM of /proc/self/status, in bytes; 0 where unknown.
long long peak_memory_bytes() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atoll(line.c_str() + 6) * 1024;
  return 0;
}

void write_status(const fs::path& dir, const SweepRun& r, const nlohmann::json& j) {
  write_file_atomic(status_path(dir, r), j.dump(2) + "\n");
}

nlohmann::json read_status_file(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return nullptr;
  try {
    return nlohmann::json::parse(read_file(p));
  } catch (const std::exception&) {
    return nullptr;
  }
}

nlohmann::json read_status(const fs::path& dir, const SweepRun& r) { return read_status_file(status_path(dir, r)); }

}  // namespace

std::string recorded_error(const fs::path& dir, const std::string& name) {
  const nlohmann::json s = read_status_file(dir / "status" / (name + ".json"));
  return s.is_object() && s.value("status", "") == "failed" ? s.value("error", "") : "";
}

namespace {

// Exit codes of a child process that trained one run.
constexpr int kChildTrained = 0, kChildComplete = 10, kChildFailed = 11, kChildBusy = 12, kChildInterrupted = 13;

int child_code(RunOutcome::Result r) {
  switch (r) {
    case RunOutcome::Result::trained: return kChildTrained;
    case RunOutcome::Result::complete: return kChildComplete;
    case RunOutcome::Result::failed: return kChildFailed;
    case RunOutcome::Result::busy: return kChildBusy;
    case RunOutcome::Result::interrupted: return kChildInterrupted;
  }
  return kChildFailed;
}

}  // namespace

bool launched_by_mpi_with_peers() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (const char* s = std::getenv(v); s && std::atoi(s) > 1) return true;
  return false;
}

void check_sweep_folder(const fs::path& dir, const SweepGrid& g, FolderKind kind, const std::string& option) {
  if (dir.empty()) throw InputError(option + ": must not be empty");
  const FolderInfo f = folder_kind(dir);
  const char* what = kind == FolderKind::sweep ? "sweep" : "reproduce";
  // A folder of the user's other files (notes, a batch system's logs) takes a sweep beside
  // them: a sweep writes only runs/, status/ and its named files.
  if (f.kind != FolderKind::missing && f.kind != FolderKind::empty && f.kind != FolderKind::foreign && f.kind != kind)
    throw InputError(option + ": " + dir.string() + " is " + describe(f) + ", not a " + what + " folder (choose another " +
                     option + ")");
  for (const auto& r : g.runs) {
    const RunInspection in = inspect_run(run_dir(dir, r), &r.params);
    if (in.state == RunState::other_config || in.state == RunState::other_kind)
      throw InputError(option + ": " + run_dir(dir, r).string() + (in.state == RunState::other_config
                                                                         ? " holds a run of another configuration: " + in.detail
                                                                         : " is " + in.detail) +
                       " (" + what + " into another " + option + ", or remove it)");
  }
}

std::vector<fs::path> make_sweep_folders(const fs::path& dir, FolderKind kind, const std::string& option) {
  const fs::path marker = dir / (kind == FolderKind::sweep ? kSweepMarker : kReproduceMarker);
  const auto missing = [](const fs::path& p) {
    std::error_code ec;
    return fs::symlink_status(p, ec).type() == fs::file_type::not_found;
  };
  // What this makes, so that a failure (a full disk) takes it away again and leaves the rest.
  std::vector<fs::path> made;
  fs::path top;
  for (fs::path p = dir; !p.empty() && missing(p); p = p.parent_path()) top = p;
  if (!top.empty()) made.push_back(top);
  else
    for (const fs::path& p : {dir / "runs", dir / "status", marker})
      if (missing(p)) made.push_back(p);
  try {
    // The marker first: another process looking at a half-made folder sees its kind, never a
    // runs/ and status/ pair without one (which is how a reproduce folder of old is known).
    if (missing(marker)) write_marker(dir, kind);
    for (const char* sub : {"runs", "status"}) {
      std::error_code ec;
      fs::create_directories(dir / sub, ec);
      if (ec || !fs::is_directory(dir / sub))
        throw InputError(option + ": cannot create folder " + (dir / sub).string() + (ec ? ": " + ec.message() : ""));
    }
  } catch (const FileError& e) {
    undo_made(made);
    throw InputError(option + ": " + e.what());
  } catch (...) {
    undo_made(made);
    throw;
  }
  return made;
}

void undo_made(const std::vector<fs::path>& made) {
  for (const auto& p : made) {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
}

void prepare_sweep_dir(const fs::path& dir, std::string_view grid_text, const std::string& option) {
  std::vector<fs::path> made = make_sweep_folders(dir, FolderKind::sweep, option);
  std::error_code ec;
  if (fs::symlink_status(sweep_lock_path(dir), ec).type() == fs::file_type::not_found) made.push_back(sweep_lock_path(dir));
  try {
    FileLock lock(sweep_lock_path(dir), true);
    remove_temporaries(dir, "grid.toml");
    write_file_atomic(dir / "grid.toml", grid_text);
  } catch (const std::exception& e) {
    // A sweep that could not even write its grid leaves no skeleton it made.
    undo_made(made);
    throw InputError(option + ": " + e.what());
  }
}

RunOutcome execute_sweep_run(const fs::path& dir, const SweepRun& r, bool wait_for_lock,
                             const std::function<bool()>& should_stop) {
  try {
    if (!r.error.empty()) {
      write_status(dir, r, {{"status", "failed"}, {"error", r.error}});
      return {RunOutcome::Result::failed, r.error};
    }
    const fs::path d = run_dir(dir, r);
    std::optional<HeldRun> held;
    try {
      held = HeldRun::hold(d, &r.params, RunUse::carry_on, "sweep", wait_for_lock);
    } catch (const RunBusy&) {
      return {RunOutcome::Result::busy, ""};
    }
    remove_temporaries(dir / "status", r.name);
    if (held->state() == RunState::complete) {
      // No status, or an unreadable one: killed between the run's summary and its status.
      const nlohmann::json status = read_status(dir, r);
      if (!status.is_object() || status.value("status", "") != "done")
        write_status(dir, r, {{"status", "done"}, {"peak_memory_bytes", nullptr}});
      return {RunOutcome::Result::complete, ""};
    }
    // A damaged checkpoint (checkpoints are renamed into place whole, so not a kill) fails
    // the run and is kept for its owner to look at; it is never deleted here.
    std::unique_ptr<Trainer> trainer = held->trainer();
    reset_peak_memory();
    TrainHooks hooks;
    hooks.should_stop = should_stop;
    try {
      if (held->folder().train(*trainer, hooks) == TrainStatus::interrupted) return {RunOutcome::Result::interrupted, ""};
    } catch (...) {
      // A run that saved nothing (a full disk, an unstable crawler) leaves nothing behind.
      if (held->state() != RunState::resumable && !held->folder().has_checkpoint()) held->discard();
      throw;
    }
    char host[256] = "";
    ::gethostname(host, sizeof host - 1);
    // Who trained it, for the curious and for tests: not part of any result.
    write_status(dir, r, {{"status", "done"}, {"peak_memory_bytes", peak_memory_bytes()}, {"host", host}, {"pid", ::getpid()}});
    return {RunOutcome::Result::trained, ""};
  } catch (const std::exception& e) {
    try {
      write_status(dir, r, {{"status", "failed"}, {"error", e.what()}});
    } catch (const std::exception&) {
    }
    return {RunOutcome::Result::failed, e.what()};
  }
}

bool run_sweep_local(const fs::path& dir, const SweepGrid& g, const std::vector<int>& order, int jobs,
                     const SweepHooks& hooks) {
  struct Item {
    int run;
    bool wait;
  };
  std::deque<Item> queue;
  for (int r : order) queue.push_back({r, false});
  std::map<pid_t, int> running;
  const pid_t parent = ::getpid();
  bool stopped = false, told_children = false;
  auto stop_requested = [&] { return hooks.should_stop && hooks.should_stop(); };
  while (true) {
    if (!stopped && stop_requested()) stopped = true;
    while (!stopped && static_cast<int>(running.size()) < jobs && !queue.empty()) {
      const Item it = queue.front();
      queue.pop_front();
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = ::fork();
      if (pid < 0) throw FileError(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        // The child dies with the sweep: a killed sweep leaves no orphan training on.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(kChildInterrupted);
        const RunOutcome o = execute_sweep_run(dir, g.runs[static_cast<size_t>(it.run)], it.wait, hooks.should_stop);
        std::fflush(stderr);
        ::_exit(child_code(o.result));
      }
      running[pid] = it.run;
      if (hooks.on_start) hooks.on_start(it.run);
    }
    if (running.empty() && (queue.empty() || stopped)) break;
    if (stopped && !told_children) {
      // A sweep stopped by SIGTERM (a batch system's time limit) lets every run checkpoint.
      for (const auto& [pid, run] : running) ::kill(pid, SIGTERM);
      told_children = true;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto at = running.find(pid);
    if (at == running.end()) continue;
    const int run = at->second;
    running.erase(at);
    const SweepRun& r = g.runs[static_cast<size_t>(run)];
    RunOutcome o;
    if (WIFEXITED(status)) {
      switch (WEXITSTATUS(status)) {
        case kChildTrained: o.result = RunOutcome::Result::trained; break;
        case kChildComplete: o.result = RunOutcome::Result::complete; break;
        case kChildBusy: o.result = RunOutcome::Result::busy; break;
        case kChildInterrupted: o.result = RunOutcome::Result::interrupted; break;
        default: {
          o.result = RunOutcome::Result::failed;
          o.error = recorded_error(dir, r.name);
          if (o.error.empty()) o.error = "exit code " + std::to_string(WEXITSTATUS(status));
        }
      }
    } else {
      o.result = RunOutcome::Result::failed;
      o.error = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
      const fs::path run_lock = run_dir(dir, r) / kLockFile;
      if (fs::is_directory(run_dir(dir, r)) && !lock_held_elsewhere(run_lock))
        write_status(dir, r, {{"status", "failed"}, {"error", o.error}});
    }
    if (o.result == RunOutcome::Result::busy) {
      // Another invocation trains it: do the rest first, then wait for it to finish there.
      queue.push_back({run, true});
      continue;
    }
    if (hooks.on_outcome) hooks.on_outcome(run, o);
  }
  return !stopped;
}

// Summary ----------------------------------------------------------------------------------

namespace {

enum class RecordState { done, failed, missing };

struct RunRecord {
  RecordState state = RecordState::missing;
  RunSummary summary;
  std::string error;
  nlohmann::json peak_memory;  // bytes, or null
};

RunRecord read_record(const fs::path& dir, const SweepRun& r) {
  RunRecord rec;
  const fs::path d = run_dir(dir, r);
  const nlohmann::json status = read_status(dir, r);
  // A process that holds a complete run's lock a moment (another sweep looking at it) changes
  // nothing of its results: the files alone say whether it is done.
  const RunInspection in = inspect_run(d, &r.params, false);
  if (in.state == RunState::other_config || in.state == RunState::other_kind) {
    // Never counted as done: its results are not this grid's.
    rec.state = RecordState::failed;
    rec.error = d.string() + (in.state == RunState::other_config ? " holds a run of another configuration: " : " is ") + in.detail;
    return rec;
  }
  if (in.state == RunState::complete) {
    try {
      rec.summary = RunFolder::open(d, "sweep").read_summary();
      rec.state = RecordState::done;
      if (status.is_object() && status.contains("peak_memory_bytes")) rec.peak_memory = status["peak_memory_bytes"];
      return rec;
    } catch (const std::exception& e) {
      rec.state = RecordState::failed;
      rec.error = e.what();
      return rec;
    }
  }
  if (status.is_object() && status.value("status", "") == "failed") {
    rec.state = RecordState::failed;
    rec.error = status.value("error", "");
  }
  return rec;
}

const char* state_name(RecordState s) { return s == RecordState::done ? "done" : s == RecordState::failed ? "failed" : "missing"; }

// A grid value as JSON: a number where it is one (JSON has no inf), else its text.
nlohmann::json value_json(const TrainParams& p, const std::string& field) {
  const std::string t = sweep_value_text(p, field);
  if (field == "arch") return t;
  if (t == "true" || t == "false") return t == "true";
  if (t.find_first_not_of("0123456789-") == std::string::npos) return std::stoll(t);
  if (t == "inf" || t == "-inf" || t == "nan") return t;
  return std::stod(t);
}

}  // namespace

bool is_memory_failure(const std::string& error) { return error.rfind("max_table_gb", 0) == 0; }

SweepCounts count_sweep(const fs::path& dir, const SweepGrid& g) {
  SweepCounts c;
  for (const auto& r : g.runs) {
    ++c.total;
    const RunRecord rec = read_record(dir, r);
    switch (rec.state) {
      case RecordState::done: ++c.done; break;
      case RecordState::failed:
        ++c.failed;
        c.failed_memory += is_memory_failure(rec.error);
        break;
      case RecordState::missing: ++c.missing; break;
    }
  }
  return c;
}

nlohmann::json sweep_summary_json(const fs::path& dir, const SweepGrid& g) {
  SweepCounts c;
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : g.runs) {
    const RunRecord rec = read_record(dir, r);
    ++c.total;
    nlohmann::json j;
    j["name"] = r.name;
    j["status"] = state_name(rec.state);
    nlohmann::json values;
    for (const auto& col : g.columns) values[col] = value_json(r.params, col);
    j["values"] = values;
    j["seed_index"] = r.seed_index;
    j["seed"] = r.params.seed;
    j["run"] = rec.state == RecordState::done ? to_json(rec.summary) : nlohmann::json(nullptr);
    j["error"] = rec.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(rec.error);
    j["peak_memory_bytes"] = rec.peak_memory;
    (rec.state == RecordState::done ? c.done : rec.state == RecordState::failed ? c.failed : c.missing) += 1;
    runs.push_back(std::move(j));
  }
  nlohmann::json s;
  s["runs_total"] = c.total;
  s["runs_done"] = c.done;
  s["runs_failed"] = c.failed;
  s["runs_missing"] = c.missing;
  s["seeds"] = g.seeds;
  s["base_seed"] = g.base_seed;
  s["runs"] = std::move(runs);
  return s;
}

SweepCounts write_sweep_summary(const fs::path& dir, const SweepGrid& g) {
  std::vector<std::string> header = {"name", "status"};
  header.insert(header.end(), g.columns.begin(), g.columns.end());
  for (const char* h : {"seed_index", "seed", "best_velocity", "best_half_mean", "best_half_std", "unique_policies",
                        "converged_episode", "attempts", "learning_steps", "error", "wall_seconds", "peak_memory_mb"})
    header.emplace_back(h);
  CsvWriter csv(header);
  const nlohmann::json doc = sweep_summary_json(dir, g);
  for (size_t i = 0; i < g.runs.size(); ++i) {
    const SweepRun& r = g.runs[i];
    const nlohmann::json& j = doc["runs"][i];
    csv.field(r.name).field(j["status"].get<std::string>());
    for (const auto& col : g.columns) csv.field(sweep_value_text(r.params, col));
    csv.field(r.seed_index).field(r.params.seed);
    if (!j["run"].is_null()) {
      const RunSummary s = summary_from_json(j["run"], r.name);
      csv.field(s.best_velocity).field(s.best_half_mean).field(s.best_half_std).field(s.unique_policies);
      if (s.converged_episode > 0) csv.field(s.converged_episode);
      else csv.field("");
      csv.field(s.attempts).field(s.learning_steps).field("").field(s.wall_seconds);
    } else {
      for (int k = 0; k < 7; ++k) csv.field("");
      csv.field(j["error"].is_null() ? "" : j["error"].get<std::string>()).field("");
    }
    const nlohmann::json& mem = j["peak_memory_bytes"];
    if (mem.is_number()) csv.field(format_num("%.1f", mem.get<double>() / 1e6));
    else csv.field("");
    csv.end_row();
  }
  FileLock lock(sweep_lock_path(dir), true);
  remove_temporaries(dir, "summary.");
  write_file_atomic(dir / "summary.csv", csv.text());
  write_file_atomic(dir / "summary.json", doc.dump(2) + "\n");
  return {doc["runs_total"].get<int>(), doc["runs_done"].get<int>(), doc["runs_failed"].get<int>(),
          doc["runs_missing"].get<int>()};
}

// Progress --------------------------------------------------------------------------------

SweepTally::SweepTally(const SweepGrid& g, const std::vector<int>& mine) : g_(g), total_(static_cast<int>(mine.size())) {
  for (int r : mine) cost_left_ += g.runs[static_cast<size_t>(r)].cost;
  start_ = now_seconds();
}

void SweepTally::started(int) {
  ++running_;
  ++handed_out_;
}

void SweepTally::finished(int run, const RunOutcome& o) {
  if (running_ > 0) --running_;
  const double cost = g_.runs[static_cast<size_t>(run)].cost;
  cost_left_ -= cost;
  switch (o.result) {
    case RunOutcome::Result::trained: ++trained_; cost_trained_ += cost; break;
    case RunOutcome::Result::complete: ++complete_; break;
    case RunOutcome::Result::failed: ++failed_; break;
    default: break;
  }
}

std::string SweepTally::line() const {
  char eta[64] = "ETA after the first run";
  if (trained_ + complete_ + failed_ == total_) {
    std::snprintf(eta, sizeof eta, "all done");
  } else if (cost_trained_ > 0) {
    // Seconds per unit of expected cost so far, times the cost still ahead.
    const double s = (now_seconds() - start_) / cost_trained_ * std::max(0.0, cost_left_);
    if (s >= 3600) std::snprintf(eta, sizeof eta, "ETA %dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
    else if (s >= 60) std::snprintf(eta, sizeof eta, "ETA %dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
    else std::snprintf(eta, sizeof eta, "ETA %.0fs", s);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "sweep: %d/%d runs (%d trained, %d already complete), %d failed, %d running | %s",
                trained_ + complete_ + failed_, total_, trained_, complete_, failed_, running_, eta);
  return buf;
}

}  // namespace crawlerlab
