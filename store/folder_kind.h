// What kind of CrawlerLab folder a path is, read from what it holds, without following links.
// Each folder a command writes carries a marker of its kind, so that no command writes into
// another's: a run folder (.crawlerlab-run, store/run_folder.h), a sweep folder
// (.crawlerlab-sweep, store/sweep.h) and a reproduce folder (.crawlerlab-reproduce). Folders
// written before the markers existed are known by their files.
#pragma once

#include <filesystem>
#include <string>

namespace crawlerlab {

enum class FolderKind {
  missing,    // nothing there (not even a dangling link)
  empty,      // an empty folder, or one holding only a lock file
  run,        // a training run
  sweep,      // a sweep's folder
  reproduce,  // a reproduce output folder
  file,       // a file, not a folder
  symlink,    // a symbolic link (commands write through none)
  foreign,    // a folder with files of something else
  unreadable, // a folder that cannot be listed
};

struct FolderInfo {
  FolderKind kind = FolderKind::missing;
  std::string evidence;  // the entry that decided it: "grid.toml", "notes.txt", ...
};

// The kind of `path`.
FolderInfo folder_kind(const std::filesystem::path& path);
// "a sweep folder (it holds grid.toml)", "a symbolic link", ...: for messages.
std::string describe(const FolderInfo& f);

// The marker file of a kind, and the lock file every writer of a folder holds.
inline constexpr const char* kRunMarker = ".crawlerlab-run";
inline constexpr const char* kSweepMarker = ".crawlerlab-sweep";
inline constexpr const char* kReproduceMarker = ".crawlerlab-reproduce";
inline constexpr const char* kLockFile = ".lock";

// Writes the marker of `kind` (run, sweep or reproduce) into the existing folder `dir`.
void write_marker(const std::filesystem::path& dir, FolderKind kind);

}  // namespace crawlerlab
