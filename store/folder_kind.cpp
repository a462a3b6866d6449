#include "store/folder_kind.h"

#include <optional>
#include <string_view>

#include "io/atomic_file.h"

namespace crawlerlab {

namespace fs = std::filesystem;

namespace {

bool exists_no_follow(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() != fs::file_type::not_found && !ec;
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::regular;
}

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::directory;
}

const char* marker_of(FolderKind k) {
  switch (k) {
    case FolderKind::run: return kRunMarker;
    case FolderKind::sweep: return kSweepMarker;
    case FolderKind::reproduce: return kReproduceMarker;
    default: return nullptr;
  }
}

// An AtomicFile temporary of a marker (".MARKER.tmp<pid>-<n>"): what a kill during
// write_marker leaves in a folder CrawlerLab was making, never the user's.
bool is_marker_temporary(const std::string& name) {
  const std::string target = temporary_target(name);
  for (FolderKind k : {FolderKind::run, FolderKind::sweep, FolderKind::reproduce})
    if (target == marker_of(k)) return true;
  return false;
}

// What a folder without a marker is: one from before the markers, one of other files, or empty.
FolderInfo unmarked_kind(const fs::path& path) {
  std::error_code ec;
  if (is_file(path / "grid.toml")) return {FolderKind::sweep, "grid.toml"};
  if (is_file(path / "config.toml")) {
    for (const char* f : {"summary.json", "checkpoint.bin", "INCOMPLETE"})
      if (exists_no_follow(path / f)) return {FolderKind::run, f};
  }
  if (is_dir(path / "runs") && is_dir(path / "status")) return {FolderKind::reproduce, "runs/"};
  fs::directory_iterator it(path, ec), end;
  if (ec) return {FolderKind::unreadable, ec.message()};
  for (; it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name != kLockFile && !is_marker_temporary(name)) return {FolderKind::foreign, name};
  }
  if (ec) return {FolderKind::unreadable, ec.message()};
  return {FolderKind::empty, ""};
}

}  // namespace

FolderInfo folder_kind(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (st.type() == fs::file_type::not_found) return {FolderKind::missing, ""};
  if (st.type() == fs::file_type::symlink) return {FolderKind::symlink, ""};
  if (st.type() != fs::file_type::directory) return {FolderKind::file, ""};
  const auto marked = [&path]() -> std::optional<FolderInfo> {
    for (FolderKind k : {FolderKind::run, FolderKind::sweep, FolderKind::reproduce})
      if (exists_no_follow(path / marker_of(k))) return FolderInfo{k, marker_of(k)};
    return std::nullopt;
  };
  if (const auto m = marked()) return *m;
  const FolderInfo unmarked = unmarked_kind(path);
  // A writer makes its marker before anything else and keeps it while it writes, so files that
  // came while the folder was read (a run started and finished meanwhile shows config.toml
  // without the INCOMPLETE it had) are a marked folder's: look for the marker again.
  if (unmarked.kind != FolderKind::sweep && unmarked.kind != FolderKind::run && unmarked.kind != FolderKind::reproduce)
    if (const auto m = marked()) return *m;
  return unmarked;
}

std::string describe(const FolderInfo& f) {
  const std::string because = f.evidence.empty() ? "" : " (it holds " + f.evidence + ")";
  switch (f.kind) {
    case FolderKind::missing: return "missing";
    case FolderKind::empty: return "an empty folder";
    case FolderKind::run: return "a run folder" + because;
    case FolderKind::sweep: return "a sweep folder" + because;
    case FolderKind::reproduce: return "a reproduce folder" + because;
    case FolderKind::file: return "a file, not a folder";
    case FolderKind::symlink: return "a symbolic link (CrawlerLab writes through none)";
    case FolderKind::foreign: return "a folder of other files (it holds " + f.evidence + ")";
    case FolderKind::unreadable: return "a folder that cannot be read: " + f.evidence;
  }
  return "";
}

void write_marker(const fs::path& dir, FolderKind kind) {
  const char* m = marker_of(kind);
  if (!m) return;
  // The marker's text is for a person who finds the folder; commands read only its presence.
  const char* what = kind == FolderKind::run ? "a training run" : kind == FolderKind::sweep ? "a sweep" : "a reproduce output";
  write_file_atomic(dir / m, std::string("CrawlerLab: this folder holds ") + what + "\n");
}

}  // namespace crawlerlab
