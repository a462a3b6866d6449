// The one atomic file writer: every file CrawlerLab writes goes to a uniquely named temporary
// beside its target and is renamed into place when complete, so a killed process leaves
// complete files or none, and two processes writing the same target never share a temporary.
// Live temporaries are registered so that a signal handler can remove them, and a temporary
// that a SIGKILLed process left is removed by the next writer of the same target.
#pragma once

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "io/errors.h"

namespace crawlerlab {

// A file being written atomically: bytes go to temp_path() until commit() renames it onto the
// target (onto the file it leads to, when the target is a symbolic link). A folder or target
// that is a symbolic link leading nowhere is refused (FileError), never replaced. Destroyed
// uncommitted (an exception, an abandoned render), it removes the temporary and the folders it
// created. Missing folders of the target are created here, when something is about to be
// written into them, so input refused earlier leaves no empty folder.
class AtomicFile {
 public:
  // Prepares a temporary for `target` (".NAME.tmp<pid>-<n>" in the same folder, created with
  // its parents when missing), after removing temporaries of `target` whose process is gone.
  // With `open_stream`, opens it for write(); a writer with its own I/O (libav) passes false.
  explicit AtomicFile(std::filesystem::path target, bool open_stream = true);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Appends bytes to the temporary; throws FileError naming the target on a short write.
  void write(const void* data, std::size_t n);
  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  // Closes the temporary and renames it onto the target; throws FileError (and removes the
  // temporary) when that fails.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  [[noreturn]] void fail(const std::string& why);
  // Removes the temporary and the folders this object created (when empty), then release().
  void discard();
  // Takes the temporary out of the registry of live ones; the object is done.
  void release();
  std::filesystem::path target_, temp_;
  std::filesystem::path dest_;  // the file the rename replaces: target_, or where its link leads
  std::FILE* f_ = nullptr;
  bool done_ = false;         // committed, or discarded after a failure
  int slot_ = -1;             // index in the registry of live temporaries; -1: not registered
  std::size_t keep_len_ = 0;  // folders of temp_ longer than this prefix were created here
  bool created_dirs_ = false;
  bool fresh_ = false;  // nothing was at dest_ when this was made: a NewFiles scope may undo it
};

// A command's outputs as one result. While one lives, each file that an AtomicFile commits on
// this thread where nothing was before is noted, with the folders made for it; destroyed before
// keep() (an exception, a full disk half-way), it removes them again, so a command that fails
// leaves nothing it made. Files that were there before keep the bytes written into them.
class NewFiles {
 public:
  // Becomes this thread's scope until destroyed (an outer one resumes then).
  NewFiles();
  ~NewFiles();
  NewFiles(const NewFiles&) = delete;
  NewFiles& operator=(const NewFiles&) = delete;

  // The result is complete: nothing is removed, and an outer scope takes the files over.
  void keep();
  // Notes a file just committed (AtomicFile's business): removed again unless kept.
  static void note(const std::filesystem::path& file, std::size_t keep_len);

 private:
  struct Made {
    std::filesystem::path file;
    std::size_t keep_len;  // folders of `file` longer than this prefix were made for it
  };
  std::vector<Made> made_;
  NewFiles* outer_;
  bool kept_ = false;
};

// Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV and SIGBUS that
// remove every live temporary (and the folders made for it), then die of the same signal. A
// signal whose disposition is not the default (ignored under nohup, a sanitizer's) is left
// alone; a handler installed later (train's SIGINT checkpoint) wins while it is installed.
void remove_temporaries_on_signals();

// NAME, when `entry` is the name of an AtomicFile temporary ".NAME.tmp<pid>-<n>"; "" otherwise.
// The one place that knows the form: whoever clears what a killed writer left asks it.
std::string temporary_target(std::string_view entry);

// Removes the temporaries of `target` (".NAME.tmp<pid>-<n>" beside it) whose process no
// longer runs: what a SIGKILL leaves. Returns how many it removed.
int remove_stale_temporaries(const std::filesystem::path& target);

// The deepest of `path` and its lexical parents that is there, a symbolic link counting as
// there even when it leads nowhere; empty when none is (a relative path in a fresh folder).
std::filesystem::path deepest_present(const std::filesystem::path& path);

// Why `path` cannot be written through, when it is a symbolic link that leads nowhere
// (dangling, or looping): "P is a symbolic link to T, which ..."; empty otherwise.
std::string broken_link(const std::filesystem::path& path);

// Writes `bytes` to `path` atomically.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);
// Writes the concatenation of `parts` atomically, without joining them in memory first (a
// central Q table is gigabytes).
void write_file_atomic(const std::filesystem::path& path, std::initializer_list<std::string_view> parts);
// Reads a whole file; throws FileError naming the path when it cannot, and for what is not a
// regular file (a FIFO or a device would block the read, or never end it).
std::string read_file(const std::filesystem::path& path);
// Reads a file a user named with `option`: read_file, with its errors as InputError naming `option`.
std::string read_input_file(const std::filesystem::path& path, const std::string& option);

}  // namespace crawlerlab
