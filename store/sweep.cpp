#include "store/sweep.h"

#include <unistd.h>

#include <cmath>

#include "io/atomic_file.h"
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
    const std::string target = temporary_target(e.path().filename().string());
    if (!target.empty() && target.compare(0, prefix.size(), prefix) == 0) fs::remove(e.path(), ec);
  }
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
  // Runs named by the sweeps' former scheme (-s<index>) hold other seeds: a sweep beside them
  // would mix two ensembles of the same points.
  if (kind == FolderKind::sweep)
    if (const std::string former = former_scheme_run(dir, g); !former.empty())
      throw InputError(option + ": " + former + " (sweep into another " + option + ", or remove it)");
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

fs::path sweep_run_dir(const fs::path& dir, const SweepRun& r) { return run_dir(dir, r); }

void record_run_failed(const fs::path& dir, const SweepRun& r, const std::string& error) {
  write_status(dir, r, {{"status", "failed"}, {"error", error}});
}

void record_run_trained(const fs::path& dir, const SweepRun& r, long long peak_memory_bytes) {
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  write_status(dir, r, {{"status", "done"}, {"peak_memory_bytes", peak_memory_bytes}, {"host", host}, {"pid", ::getpid()}});
}

void record_run_complete(const fs::path& dir, const SweepRun& r) {
  const nlohmann::json status = read_status(dir, r);
  if (!status.is_object() || status.value("status", "") != "done")
    write_status(dir, r, {{"status", "done"}, {"peak_memory_bytes", nullptr}});
}

void remove_status_temporaries(const fs::path& dir, const SweepRun& r) { remove_temporaries(dir / "status", r.name); }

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
  // By the field's type, from the text of the CSV column, so that both show the same value.
  const std::string t = sweep_value_text(p, field);
  const std::optional<ConstFieldRef> r = train_field_ref(p, field);
  if (!r || std::holds_alternative<ChoiceView>(*r)) return t;
  if (std::holds_alternative<const bool*>(*r)) return t == "true";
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
  // Only where the grid names some, so that other sweeps' summaries keep their bytes.
  if (!g.common_seeds.empty()) s["common_seeds"] = g.common_seeds;
  s["runs"] = std::move(runs);
  return s;
}

SweepCounts write_sweep_summary(const fs::path& dir, const SweepGrid& g) {
  std::vector<std::string> header = {"name", "status"};
  header.insert(header.end(), g.columns.begin(), g.columns.end());
  for (const char* h : {"seed_index", "seed", "best_velocity", "best_half_mean", "best_half_std", "unique_policies",
                        "converged_episode", "attempts", "learning_steps", "training_policy_velocity",
                        "collapse_episode", "error", "wall_seconds", "peak_memory_mb"})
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
      csv.field(s.attempts).field(s.learning_steps);
      // Empty where not recorded: runs stored before the field, or a collapse that never came.
      if (std::isnan(s.training_policy_velocity)) csv.field("");
      else csv.field(s.training_policy_velocity);
      if (s.collapse_episode > 0) csv.field(s.collapse_episode);
      else csv.field("");
      csv.field("").field(s.wall_seconds);
    } else {
      for (int k = 0; k < 9; ++k) csv.field("");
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

}  // namespace crawlerlab
