#include "store/run_folder.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "engine/random.h"
#include "io/atomic_file.h"
#include "io/binary.h"
#include "io/clock.h"
#include "io/csv.h"
#include "io/file_lock.h"
#include "io/npy.h"
#include "store/config_toml.h"
#include "store/folder_kind.h"
#include "store/policy_file.h"

namespace crawlerlab {

namespace fs = std::filesystem;

namespace {

// A checkpoint file: this magic (its last two characters the format's version), the digest of
// the run's configuration, the trainer's state (Trainer::save: counters, generator, the steps
// played of the episode in progress, so that a checkpoint can be taken inside an episode, the
// learning curve, and for keyed tables the visited rows), the Q tables' values, and a CRC-32 of
// everything before it as the last 4 bytes. The version is Trainer::kStateFormat; a file of
// an older version Trainer::load still reads is resumed, any other refused.
constexpr char kMagicPrefix[6] = {'C', 'R', 'L', 'B', 'C', 'K'};
constexpr std::size_t kChecksumBytes = sizeof(std::uint32_t);
constexpr const char* kIncompleteMarker = "INCOMPLETE";

// Whether anything is at `p`, a dangling link too.
bool present(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() != fs::file_type::not_found && !ec;
}

// zlib's crc32 over any length (its length argument is 32-bit).
std::uint32_t crc_update(std::uint32_t crc, const void* data, std::size_t n) {
  const auto* p = static_cast<const Bytef*>(data);
  while (n > 0) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = static_cast<std::uint32_t>(crc32(crc, p, chunk));
    p += chunk;
    n -= chunk;
  }
  return crc;
}

// True when the checkpoint's last 4 bytes are the CRC-32 of the bytes before them.
bool checksum_matches(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!in || ec || size < kChecksumBytes) return false;
  std::uint64_t left = size - kChecksumBytes;
  std::vector<char> buf(1 << 20);
  std::uint32_t crc = static_cast<std::uint32_t>(crc32(0, Z_NULL, 0));
  while (left > 0) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(left, buf.size()));
    if (!in.read(buf.data(), static_cast<std::streamsize>(n))) return false;
    crc = crc_update(crc, buf.data(), n);
    left -= n;
  }
  std::uint32_t stored = 0;
  in.read(reinterpret_cast<char*>(&stored), sizeof stored);
  return in && stored == crc;
}

// FNV-1a of the configuration's text: a checkpoint resumes only the configuration that wrote
// it, and a field added to the tables is covered without anyone listing it here.
std::uint64_t config_digest(const TrainParams& p) {
  return fnv1a64(toml_text(train_config_document(p)));
}

// How to continue a run whose folder the message has just named: the command line's option, or
// Python's argument of the same call.
std::string resume_option(Audience a) { return a == Audience::python ? "train(..., resume=True)" : "--resume"; }

// How to look at a completed run from Python (the command line's refusals name no reader).
std::string python_read_hint(const std::string& shown) { return "read it with crawlerlab.read_run(" + shown + ")"; }

}  // namespace

RunFolder RunFolder::create(const fs::path& dir, const TrainParams& p, const std::string& option, Audience audience) {
  std::error_code ec;
  if (fs::exists(dir / "checkpoint.bin", ec) || fs::exists(dir / "summary.json", ec))
    throw InputError(option + ": " + shown_path(audience, dir.string()) + " already holds a run (continue it with " +
                     resume_option(audience) + ", or choose another " + option + ")");
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(option + ": cannot create folder " + shown_path(audience, dir.string()) + (ec ? ": " + ec.message() : ""));
  // Before anything else, so that a folder killed at any point says what it is.
  write_marker(dir, FolderKind::run);
  write_file_atomic(dir / kIncompleteMarker,
                    "This run is not finished. Continue it with: " + resume_command(audience, dir.string()) +
                        "\n(without checkpoint.bin, nothing was saved yet: train it again)\n");
  write_file_atomic(dir / "config.toml", toml_text(train_config_document(p)));
  return RunFolder(dir, p);
}

// Lifecycle ------------------------------------------------------------------------------------

namespace {

// The entries a run writes into its folder: what discard() may remove and nothing else.
bool is_run_entry(const std::string& name) {
  static const char* const kFiles[] = {kRunMarker,      kLockFile,       kIncompleteMarker, "config.toml",
                                       "learning_curve.csv", "checkpoint.bin", "policies.csv", "policies.npy",
                                       "best_policy.json", "training_policy.json", "summary.json"};
  for (const char* f : kFiles)
    if (name == f) return true;
  if (name.rfind("q_table_", 0) == 0 && name.size() > 4 && name.compare(name.size() - 4, 4, ".npy") == 0) return true;
  // An AtomicFile temporary of one of them.
  const std::string target = temporary_target(name);
  return !target.empty() && is_run_entry(target);
}

// One node's text in a TOML document: how a value reads in a message.
std::string node_text(const toml::node& n) {
  std::ostringstream ss;
  n.visit([&](const auto& v) { ss << v; });
  return ss.str();
}

}  // namespace

std::string config_difference(const fs::path& config, const TrainParams& p) {
  const toml::table want = train_config_document(p);
  toml::table have;
  try {
    have = parse_toml_file(config, config.string());
  } catch (const std::exception& e) {
    return "its " + config.filename().string() + " cannot be read (" + e.what() + ")";
  }
  for (const auto& [section, wnode] : want) {
    const toml::table* wt = wnode.as_table();
    const toml::table* ht = have[section].as_table();
    if (!wt) continue;
    for (const auto& [key, wv] : *wt) {
      const std::string field = std::string(section.str()) + "." + std::string(key.str());
      const toml::node* hv = ht ? ht->get(key.str()) : nullptr;
      if (!hv) return field + " is missing there, " + node_text(wv) + " here";
      if (node_text(*hv) != node_text(wv)) return field + " is " + node_text(*hv) + " there, " + node_text(wv) + " here";
    }
    if (ht)
      for (const auto& [key, hv] : *ht)
        if (!wt->contains(key.str()))
          return std::string(section.str()) + "." + std::string(key.str()) + " is " + node_text(hv) + " there, not set here";
  }
  if (read_file(config) != toml_text(want)) return "its " + config.filename().string() + " is written differently";
  return "";
}

namespace {

// inspect_run: with `see_lock`, a folder whose lock another process holds is busy.
RunInspection inspect(const fs::path& dir, const TrainParams* p, bool see_lock) {
  RunInspection r;
  // The lock first: a writer holds it before it writes anything, so what it is half-way
  // through writing (its marker's temporary) is never taken for somebody else's files.
  std::error_code ec;
  if (see_lock && fs::symlink_status(dir, ec).type() == fs::file_type::directory &&
      lock_held_elsewhere(dir / kLockFile, &r.holder)) {
    r.state = RunState::busy;
    return r;
  }
  const FolderInfo kind = folder_kind(dir);
  if (kind.kind == FolderKind::missing) return r;
  if (kind.kind != FolderKind::run && kind.kind != FolderKind::empty) {
    r.state = RunState::other_kind;
    r.detail = describe(kind);
    return r;
  }
  if (kind.kind == FolderKind::empty) return r;
  const bool done = present(dir / "summary.json"), saved = present(dir / "checkpoint.bin");
  if (p && present(dir / "config.toml")) {
    r.detail = config_difference(dir / "config.toml", *p);
    if (!r.detail.empty()) {
      r.state = RunState::other_config;
      return r;
    }
  }
  r.state = done ? RunState::complete : saved ? RunState::resumable : RunState::unstarted;
  return r;
}

}  // namespace

RunInspection inspect_run(const fs::path& dir, const TrainParams* p, bool see_lock) { return inspect(dir, p, see_lock); }

namespace {

// Why `use` does not take a folder in state `r`, as a message naming `option` in the words of
// `a`; "" when it does.
std::string refusal(const fs::path& dir, const RunInspection& r, RunUse use, const std::string& option, Audience a) {
  const std::string d = shown_path(a, dir.string());
  const bool python = a == Audience::python;
  switch (r.state) {
    case RunState::fresh:
      if (use != RunUse::resume) return "";
      return option + ": " + (present(dir) ? d + " holds no run (no config.toml)" : "no such folder " + d);
    case RunState::unstarted:
      return use == RunUse::resume ? option + ": " + d + " holds an unfinished run (" + kIncompleteMarker +
                                         ") stopped before its first checkpoint: nothing to continue, train it again" +
                                         (python ? " with resume=False" : "")
                                   : "";
    case RunState::resumable:
      return use == RunUse::start ? option + ": " + d + " already holds a run (continue it with " + resume_option(a) +
                                        ", or choose another " + option + ")"
                                  : "";
    case RunState::complete:
      if (use == RunUse::carry_on) return "";
      if (python)
        return use == RunUse::resume ? option + ": " + d + " holds a completed run: nothing to continue (" + python_read_hint(d) + ")"
                                     : option + ": " + d + " already holds a run (it is complete: " + python_read_hint(d) +
                                           ", or choose another " + option + ")";
      return use == RunUse::resume ? option + ": " + d + " holds a completed run"
                                   : option + ": " + d + " already holds a run (it is complete; choose another " + option + ")";
    case RunState::other_config:
      return option + ": " + d + " already holds a run of another configuration: " + r.detail +
             " (choose another " + option + ", or remove it)";
    case RunState::other_kind:
      return option + ": " + d + " is " + r.detail + ", not a run folder (choose another " + option + ")";
    case RunState::busy:
      return option + ": " + d + " is busy: process " + (r.holder > 0 ? std::to_string(r.holder) : std::string("?")) +
             " writes it";
  }
  return "";
}

[[noreturn]] void refuse(const std::string& why, const RunInspection& r) {
  if (r.state == RunState::busy) throw RunBusy(why, r.holder);
  throw InputError(why);
}

// The deepest path on the way to `dir` that exists (links not followed); "" when none does.
fs::path deepest_existing(const fs::path& dir) {
  fs::path p = dir;
  while (!p.empty() && !present(p)) p = p.parent_path();
  return p;
}

}  // namespace

HeldRun HeldRun::hold(const fs::path& dir, const TrainParams* p, RunUse use, const std::string& option, bool wait,
                      Audience audience) {
  if (dir.empty()) throw InputError(option + ": must not be empty");
  // Decided once before anything is written, so that a refused folder stays as it was.
  RunInspection r = inspect_run(dir, p);
  if (!(wait && r.state == RunState::busy))
    if (const std::string why = refusal(dir, r, use, option, audience); !why.empty()) refuse(why, r);
  HeldRun h;
  h.dir_ = dir;
  if (r.state == RunState::fresh && !present(dir)) {
    const fs::path top = deepest_existing(dir);
    std::error_code ec, st;
    // A link on the way is followed when it leads to a folder; one that leads nowhere is refused.
    if (!top.empty() && !fs::is_directory(top, st))
      throw InputError(option + ": cannot create folder " + shown_path(audience, dir.string()) + ": " +
                       shown_path(audience, top.string()) + " is " + describe(folder_kind(top)));
    fs::create_directories(dir, ec);
    if (ec) throw InputError(option + ": cannot create folder " + shown_path(audience, dir.string()) + ": " + ec.message());
    // The topmost folder made here: discard() removes it and nothing above.
    for (fs::path q = dir; !q.empty() && q != top; q = q.parent_path()) h.made_ = q;
  }
  try {
    h.lock_ = std::make_shared<FileLock>(dir / kLockFile, wait);
  } catch (const FileError& e) {
    h.discard();
    throw InputError(option + ": " + e.what());
  }
  if (!h.lock_->locked()) {
    // Another writer took it between the look and the lock: its folder now, not ours to remove.
    RunInspection busy;
    busy.state = RunState::busy;
    busy.holder = h.lock_->holder();
    refuse(refusal(dir, busy, use, option, audience), busy);
  }
  // Under the lock, the state that counts: another writer may have finished or started it.
  r = inspect(dir, p, false);
  if (const std::string why = refusal(dir, r, use, option, audience); !why.empty()) {
    refuse(why, r);  // whatever is there now is another writer's: nothing is removed
  }
  h.state_ = r.state;
  // Only the holder writes here, and this one has written nothing yet: every temporary is what
  // a killed writer left (its process may not even be reaped yet, so its pid proves nothing).
  {
    std::error_code ec;
    std::vector<fs::path> stale;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (!temporary_target(name).empty() && is_run_entry(name) && fs::is_regular_file(it->symlink_status()))
        stale.push_back(it->path());
    }
    for (const auto& f : stale) fs::remove(f, ec);
    // A complete run (its summary.json is written last) that still holds a checkpoint or the
    // INCOMPLETE marker: a kill came between the summary and complete_run()'s removals, which
    // are done here instead.
    if (r.state == RunState::complete) {
      fs::remove(dir / "checkpoint.bin", ec);
      fs::remove(dir / kIncompleteMarker, ec);
    }
  }
  if (r.state == RunState::fresh || r.state == RunState::unstarted) {
    // Nothing of an unstarted run is worth keeping: its files go, the folder and others stay.
    if (r.state == RunState::unstarted) h.remove_run_files(false);
    try {
      h.folder_ = RunFolder::create(dir, *p, option, audience);
    } catch (...) {
      h.discard();
      throw;
    }
  } else {
    h.folder_ = RunFolder::open(dir, option);
  }
  return h;
}

std::unique_ptr<Trainer> HeldRun::trainer() const {
  if (state_ == RunState::resumable) return folder_->resume();
  return std::make_unique<Trainer>(folder_->params());
}

void HeldRun::remove_run_files(bool lock_too) const {
  std::error_code ec;
  std::vector<fs::path> mine;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (is_run_entry(name) && (lock_too || name != kLockFile)) mine.push_back(it->path());
  }
  for (const auto& f : mine) fs::remove(f, ec);
}

void HeldRun::discard() const {
  remove_run_files(true);
  // The folders hold() made, deepest first; rmdir leaves one that someone else wrote into.
  if (made_.empty()) return;
  for (fs::path p = dir_;; p = p.parent_path()) {
    if (::rmdir(p.c_str()) != 0 || p == made_ || p.empty()) break;
  }
}

RunFolder RunFolder::open(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError(option + ": no such folder " + dir.string());
  if (!fs::is_directory(dir, ec)) throw InputError(option + ": " + dir.string() + " is not a folder");
  if (!fs::is_regular_file(dir / "config.toml", ec))
    throw InputError(option + ": " + dir.string() +
                     (present(dir / "config.toml") ? " holds a config.toml that is not a regular file"
                                                   : " holds no run (no config.toml)"));
  TrainParams p;
  const fs::path cfg = dir / "config.toml";
  apply_train_document(parse_toml_file(cfg, option), p, option + " " + cfg.string(), true);
  p = resolve(p);
  if (auto err = validate(p); !err.empty()) throw InputError(option + ": " + cfg.string() + ": " + err.message);
  return RunFolder(dir, p);
}

bool RunFolder::complete() const {
  std::error_code ec;
  return fs::is_regular_file(dir_ / "summary.json", ec);
}

bool RunFolder::has_checkpoint() const {
  std::error_code ec;
  return fs::is_regular_file(dir_ / "checkpoint.bin", ec);
}

std::string RunFolder::incomplete_message(Audience audience) const {
  // What the folder holds, not what a folder of this program would: one changed by hand may lack
  // the INCOMPLETE marker or hold a folder where a file belongs.
  const fs::path summary = dir_ / "summary.json", checkpoint = dir_ / "checkpoint.bin";
  if (present(summary)) return "holds a summary.json that is not a regular file";
  if (present(checkpoint) && !has_checkpoint())
    return "holds no summary.json (not a completed run), and its checkpoint.bin is not a regular file";
  const bool marked = present(dir_ / kIncompleteMarker);
  const std::string what = marked ? "holds an unfinished run (" + std::string(kIncompleteMarker) + ")"
                                  : "holds no summary.json (not a completed run)";
  if (has_checkpoint()) return what + ": continue it with " + resume_command(audience, dir_.string());
  return what + (marked ? " stopped before its first checkpoint" : " and no checkpoint.bin") +
         ": nothing to continue, train it again";
}

// Checkpoint -----------------------------------------------------------------------------------

void RunFolder::write_checkpoint(const Trainer& t) const {
  write_curve(t);
  BinaryWriter w;
  const char version[2] = {static_cast<char>('0' + Trainer::kStateFormat / 10), static_cast<char>('0' + Trainer::kStateFormat % 10)};
  w.put_raw(kMagicPrefix, sizeof kMagicPrefix);
  w.put_raw(version, sizeof version);
  w.put<std::uint64_t>(config_digest(params_));
  const auto tables = t.save(w);
  AtomicFile f(dir_ / "checkpoint.bin");
  std::uint32_t crc = crc_update(static_cast<std::uint32_t>(crc32(0, Z_NULL, 0)), w.bytes().data(), w.bytes().size());
  f.write(w.bytes());
  for (const auto& q : tables) {
    crc = crc_update(crc, q.data(), q.size() * sizeof(double));
    f.write(q.data(), q.size() * sizeof(double));
  }
  f.write(&crc, sizeof crc);
  f.commit();
}

std::unique_ptr<Trainer> RunFolder::resume() const {
  const fs::path path = dir_ / "checkpoint.bin";
  if (!fs::is_regular_file(path)) throw FileError(path.string() + ": no checkpoint there");
  // A damaged file is refused before any field is read; the file itself is left alone.
  if (!checksum_matches(path)) throw FileError(path.string() + ": damaged checkpoint (its checksum does not match)");
  BinaryReader r(path, kChecksumBytes);
  char magic[8];
  r.get_raw(magic, sizeof magic);
  const bool digits = magic[6] >= '0' && magic[6] <= '9' && magic[7] >= '0' && magic[7] <= '9';
  const int format = digits ? (magic[6] - '0') * 10 + (magic[7] - '0') : -1;
  if (std::memcmp(magic, kMagicPrefix, sizeof kMagicPrefix) != 0 || format < Trainer::kOldestStateFormat ||
      format > Trainer::kStateFormat)
    r.fail("not a CrawlerLab checkpoint of this version");
  if (r.get<std::uint64_t>() != config_digest(params_))
    r.fail("the checkpoint was written with other parameters than " + (dir_ / "config.toml").string());
  auto t = std::make_unique<Trainer>(params_);
  t->load(r, format);
  return t;
}

TrainStatus RunFolder::train(Trainer& t, const TrainHooks& hooks) const {
  std::vector<RunJob> jobs(1);
  jobs[0].folder = this;
  jobs[0].trainer = &t;
  RunsHooks h;
  h.should_stop = hooks.should_stop;
  if (hooks.on_episode) h.on_episode = [&](int, const EpisodeInfo& info) { hooks.on_episode(info); };
  train_runs(jobs, 1, h);
  if (jobs[0].error) std::rethrow_exception(jobs[0].error);
  return jobs[0].status;
}

void RunFolder::complete_run(const Trainer& t, double wall_seconds) const {
  write_results(t, wall_seconds);
  std::error_code ec;
  fs::remove(dir_ / "checkpoint.bin", ec);
  fs::remove(dir_ / kIncompleteMarker, ec);
}

// Results --------------------------------------------------------------------------------------

void RunFolder::write_curve(const Trainer& t) const {
  std::vector<std::string> header = {"phase", "attempt", "episode", "steps", "epsilon", "alpha"};
  for (size_t k = 0; k < t.learner().tables().size(); ++k) header.push_back("G_" + std::to_string(k));
  // The speed of the greedy policy at the end of each exploration episode: a collapse of what
  // training learned shows as a fall (empty for training rows and where not recorded).
  header.push_back("greedy_velocity");
  CsvWriter csv(header);
  for (const auto& r : t.curve()) {
    csv.field(r.phase == TrainPhase::training ? "training" : "exploration").field(r.attempt).field(r.episode);
    csv.field(r.steps).field(r.epsilon).field(r.alpha).fields(r.g);
    const double v = r.phase == TrainPhase::exploration ? t.exploration_velocity(r.episode) : std::nan("");
    if (std::isnan(v)) csv.field("");
    else csv.field(v);
    csv.end_row();
  }
  write_file_atomic(dir_ / "learning_curve.csv", csv.text());
}

void RunFolder::write_results(const Trainer& t, double wall_seconds) const {
  write_curve(t);
  CsvWriter csv({"id", "multiplicity", "velocity", "first_episode"});
  const auto& ps = t.policies().policies();
  std::vector<std::int32_t> flat;
  for (size_t i = 0; i < ps.size(); ++i) {
    csv.row(i, ps[i].multiplicity, ps[i].velocity, ps[i].first_episode);
    const auto row = flatten(ps[i].policy);
    flat.insert(flat.end(), row.begin(), row.end());
  }
  write_file_atomic(dir_ / "policies.csv", csv.text());
  const size_t cols = ps.empty() ? 0 : flat.size() / ps.size();
  write_npy<std::int32_t>(dir_ / "policies.npy", flat, {ps.size(), cols});
  const auto& tables = t.learner().tables();
  for (size_t k = 0; k < tables.size(); ++k) {
    const std::string name = "q_table_" + std::to_string(k);
    const QTable& q = tables[k];
    if (!q.keyed()) {
      write_npy<double>(dir_ / (name + ".npy"), q.values(), {q.states(), q.actions()});
      continue;
    }
    // A keyed table: the rows its final attempt visited, and which states they are (every
    // other state still holds its initial values).
    std::vector<std::int32_t> states;
    std::vector<std::span<const double>> rows;
    for (auto s : q.resident_rows())
      if (q.live(s)) states.push_back(static_cast<std::int32_t>(s)), rows.push_back(q.row_values(s));
    write_npy_pieces<double>(dir_ / (name + ".npy"), rows, {rows.size(), q.actions()});
    write_npy<std::int32_t>(dir_ / (name + "_states.npy"), states, {states.size()});
  }
  const StoredPolicy& best = ps[static_cast<size_t>(t.policies().best())];
  write_file_atomic(best_policy_path(), policy_json(best.policy, best.velocity, &params_.crawler).dump(2) + "\n");
  const StoredPolicy& trained = *t.training_policy();
  write_file_atomic(dir_ / "training_policy.json", policy_json(trained.policy, trained.velocity, &params_.crawler).dump(2) + "\n");
  nlohmann::json j = to_json(summarize(t, wall_seconds));
  j["best_policy"] = policy_json(best.policy, best.velocity);
  write_file_atomic(dir_ / "summary.json", j.dump(2) + "\n");  // last: its presence marks a complete run
}

RunSummary RunFolder::read_summary() const {
  const fs::path path = dir_ / "summary.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  return summary_from_json(j, path.string());
}

PolicySet RunFolder::read_policies() const {
  const fs::path csv_path = dir_ / "policies.csv";
  std::istringstream csv(read_file(csv_path));
  const NpyArray npy = read_npy(dir_ / "policies.npy");
  std::string line;
  std::getline(csv, line);
  if (line != "id,multiplicity,velocity,first_episode") throw InputError(csv_path.string() + ": unexpected header");
  if (npy.shape.size() != 2) throw InputError((dir_ / "policies.npy").string() + ": expected a matrix");
  PolicySet set;
  const size_t cols = npy.shape[1];
  for (size_t row = 0; std::getline(csv, line); ++row) {
    StoredPolicy s;
    int id = -1;
    if (std::sscanf(line.c_str(), "%d,%d,%lf,%d", &id, &s.multiplicity, &s.velocity, &s.first_episode) != 4 ||
        id != static_cast<int>(row))
      throw InputError(csv_path.string() + ":" + std::to_string(row + 2) + ": malformed row");
    if (row >= npy.shape[0]) throw InputError((dir_ / "policies.npy").string() + ": fewer rows than policies.csv");
    std::vector<std::int32_t> flat(cols);
    for (size_t c = 0; c < cols; ++c) {
      // An action index, checked before the cast (undefined for 1e300 or NaN; 0.5 would pass as 0).
      const double v = npy.data[row * cols + c];
      if (!(v >= 0 && v <= INT32_MAX) || v != std::floor(v))
        throw InputError((dir_ / "policies.npy").string() + " row " + std::to_string(row) + ": " + format_exact(v) +
                         " is not an action");
      flat[c] = static_cast<std::int32_t>(v);
    }
    try {
      s.policy = unflatten(params_.spec(), flat);
    } catch (const std::invalid_argument& e) {
      throw InputError((dir_ / "policies.npy").string() + " row " + std::to_string(row) + ": " + e.what());
    }
    set.add_stored(s);
  }
  if (set.policies().size() != npy.shape[0]) throw InputError((dir_ / "policies.npy").string() + ": does not match policies.csv");
  return set;
}

std::vector<CurveRow> RunFolder::read_curve() const {
  const fs::path path = dir_ / "learning_curve.csv";
  std::istringstream csv(read_file(path));
  std::string line;
  std::getline(csv, line);
  // The G_k columns follow the six fixed ones; runs written before it lack greedy_velocity.
  const auto header = split_csv_line(line);
  size_t g_columns = 0;
  while (6 + g_columns < header.size() && header[6 + g_columns].rfind("G_", 0) == 0) ++g_columns;
  const bool has_greedy = 6 + g_columns < header.size() && header[6 + g_columns] == "greedy_velocity";
  std::vector<CurveRow> rows;
  while (std::getline(csv, line)) {
    const auto f = split_csv_line(line);
    if (f.size() < 7 || f.size() != 6 + g_columns + (has_greedy ? 1 : 0))
      throw InputError(path.string() + ": malformed row " + std::to_string(rows.size() + 2));
    CurveRow r;
    r.phase = f[0] == "training" ? TrainPhase::training : TrainPhase::exploration;
    try {
      r.attempt = std::stoi(f[1]);
      r.episode = std::stoi(f[2]);
      r.steps = std::stoll(f[3]);
      r.epsilon = std::stod(f[4]);
      r.alpha = std::stod(f[5]);
      for (size_t k = 6; k < 6 + g_columns; ++k) r.g.push_back(std::stod(f[k]));
    } catch (const std::exception&) {
      throw InputError(path.string() + ": malformed row " + std::to_string(rows.size() + 2));
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace crawlerlab
