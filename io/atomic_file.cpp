#include "io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <limits>
#include <signal.h>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace crawlerlab {

namespace fs = std::filesystem;

namespace {
// Threads of one process get distinct temporaries too (reproduce trains runs in parallel).
std::atomic<unsigned long> g_temp_counter{0};

// The registry of live temporaries, read by the signal handler. A handler may touch only
// lock-free atomics and static storage, hence fixed slots of fixed-size paths and no
// allocation; a slot is claimed with a compare-exchange, so threads need no lock either.
constexpr int kSlots = 256;
constexpr std::size_t kPathMax = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };
struct TempSlot {
  std::atomic<int> state{kFree};
  char temp[kPathMax];
  std::size_t keep_len;  // rmdir the temporary's folders while their path is longer than this
};
TempSlot g_slots[kSlots];
// Temporaries that found no slot (or a path too long for one): while there are any, a
// temporary named with this process's id may be live, so the stale sweep spares them.
std::atomic<int> g_unregistered{0};

int register_temp(const std::string& temp, std::size_t keep_len) {
  if (temp.size() + 1 > kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire)) continue;
    std::memcpy(g_slots[i].temp, temp.c_str(), temp.size() + 1);
    g_slots[i].keep_len = keep_len;
    g_slots[i].state.store(kLive, std::memory_order_release);
    return i;
  }
  return -1;
}

bool registered_live(const std::string& temp) {
  for (auto& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kLive && std::strcmp(s.temp, temp.c_str()) == 0) return true;
  return false;
}

// Removes `path`'s parent folders (when empty) from the deepest up to, not including, the
// first `keep_len` characters. Async-signal-safe: rmdir on a stack copy.
void remove_created_dirs(const char* path, std::size_t keep_len) {
  char buf[kPathMax];
  std::size_t n = std::strlen(path);
  if (n + 1 > sizeof buf) return;
  std::memcpy(buf, path, n + 1);
  for (;;) {
    while (n > 0 && buf[n - 1] != '/') --n;  // strip the last component
    if (n == 0) return;
    while (n > 1 && buf[n - 1] == '/') --n;  // and the slashes before it
    buf[n] = '\0';
    // A folder that create_directories never reached (it failed half-way) is skipped.
    if (n <= keep_len || (::rmdir(buf) != 0 && errno != ENOENT)) return;
  }
}

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGBUS};

extern "C" void remove_temporaries_and_die(int sig) {
  const int saved = errno;
  for (auto& s : g_slots) {
    if (s.state.load(std::memory_order_acquire) != kLive) continue;
    ::unlink(s.temp);
    remove_created_dirs(s.temp, s.keep_len);
  }
  errno = saved;
  // The default action, delivered when this handler returns (the signal is blocked until then):
  // the parent sees the process die of `sig`, as it would have without the handler.
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// The process id in ".NAME.tmp<pid>-<n>", or 0 when `entry` is not a temporary of `name`.
long temp_owner(std::string_view entry, std::string_view name) {
  if (entry.size() < name.size() + 5 || entry[0] != '.' || entry.compare(1, name.size(), name) != 0 ||
      entry.compare(1 + name.size(), 4, ".tmp") != 0)
    return 0;
  const std::size_t prefix_size = name.size() + 5;
  std::size_t i = prefix_size, digits = 0;
  long pid = 0;
  for (; i < entry.size() && entry[i] >= '0' && entry[i] <= '9' && digits < 10; ++i, ++digits) pid = pid * 10 + (entry[i] - '0');
  if (digits == 0 || pid > std::numeric_limits<pid_t>::max() || i >= entry.size() || entry[i] != '-' || i + 1 == entry.size()) return 0;
  for (++i; i < entry.size(); ++i)
    if (entry[i] < '0' || entry[i] > '9') return 0;
  return pid;
}

// Makes the folders of `dir` below `existing` one at a time; returns why it could not, or "".
// `keep_len` grows past a folder that another process made meanwhile: not ours to remove.
std::string make_folders(const fs::path& existing, const fs::path& dir, std::size_t& keep_len) {
  std::vector<fs::path> missing;
  for (fs::path p = dir; p != existing && !p.empty(); p = p.parent_path()) missing.push_back(p);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) continue;
    const int err = errno;
    std::error_code ec;
    if (err == EEXIST && fs::is_directory(*it, ec) && !fs::is_symlink(fs::symlink_status(*it, ec))) {
      keep_len = it->string().size();
      continue;
    }
    if (err == EEXIST) {
      const std::string why = broken_link(*it);
      if (!why.empty()) return why;
    }
    return "cannot create folder " + dir.string() + ": " + std::strerror(err);
  }
  return "";
}

}  // namespace

std::string temporary_target(std::string_view entry) {
  // The suffix holds no ".tmp", so only the last one can end NAME.
  const std::size_t at = entry.rfind(".tmp");
  if (at == std::string_view::npos || at < 2) return "";
  const std::string_view name = entry.substr(1, at - 1);
  return temp_owner(entry, name) != 0 ? std::string(name) : "";
}

fs::path deepest_present(const fs::path& path) {
  std::error_code ec;
  fs::path p = path;
  while (!p.empty() && !fs::exists(fs::symlink_status(p, ec))) p = p.parent_path();
  return p;
}

std::string broken_link(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(path, ec))) return "";
  const fs::path to = fs::read_symlink(path, ec);
  std::error_code follow;
  const fs::file_status st = fs::status(path, follow);
  if (fs::exists(st)) return "";
  const bool loops = follow.value() == ELOOP;
  return path.string() + " is a symbolic link to " + to.string() + (loops ? ", which loops" : ", which leads nowhere");
}

void remove_temporaries_on_signals() {
  for (int sig : kCleanupSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO)) continue;
    struct sigaction sa {};
    sa.sa_handler = remove_temporaries_and_die;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

int remove_stale_temporaries(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string name = target.filename().string();
  const long self = ::getpid();
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = temp_owner(it->path().filename().string(), name);
    if (pid <= 0) continue;
    const fs::path temp = dir / it->path().filename();
    if (pid == self) {
      // Ours by number: live unless no slot holds it (a process with our id died before us).
      if (g_unregistered.load() > 0 || registered_live(temp.string())) continue;
    } else if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) {
      continue;  // alive, or someone else's: not ours to judge
    }
    std::error_code rm;
    if (!fs::is_regular_file(fs::symlink_status(temp, rm))) continue;  // a temporary is a plain file
    if (fs::remove(temp, rm)) ++removed;
  }
  return removed;
}

AtomicFile::AtomicFile(fs::path target, bool open_stream) : target_(std::move(target)) {
  // A symbolic link at the target is written through: the rename replaces the file it leads
  // to, beside which the temporary goes, and the link stays.
  dest_ = target_;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target_, ec);
  fresh_ = !fs::exists(st);
  if (fs::is_symlink(st)) {
    const fs::path resolved = fs::canonical(target_, ec);
    if (!ec) dest_ = resolved;
  }
  const fs::path dir = dest_.has_parent_path() ? dest_.parent_path() : fs::path(".");
  // Built piecewise: GCC 12 warns falsely (-Wrestrict) on a chain of string operator+.
  std::string name = ".";
  name += dest_.filename().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += "-";
  name += std::to_string(g_temp_counter++);
  temp_ = dir / name;

  // The deepest folder that exists already: the ones below it are made here, and removed again
  // when nothing is committed into them. Lexical parents keep it a prefix of temp_'s text.
  const fs::path existing = deepest_present(dir);
  keep_len_ = existing.empty() ? 0 : existing.string().size();
  slot_ = register_temp(temp_.string(), keep_len_);
  if (slot_ < 0) ++g_unregistered;
  if (const std::string why = broken_link(existing.empty() ? fs::path(".") : existing); !why.empty()) fail(why);
  if (const std::string why = broken_link(target_); !why.empty()) fail(why);
  if (existing != dir) {
    created_dirs_ = true;
    if (const std::string why = make_folders(existing, dir, keep_len_); !why.empty()) fail(why);
    if (slot_ >= 0) g_slots[slot_].keep_len = keep_len_;
  }
  remove_stale_temporaries(dest_);
  if (open_stream) {
    f_ = std::fopen(temp_.c_str(), "wb");
    if (!f_) fail(std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (done_) return;
  if (f_) std::fclose(f_);
  f_ = nullptr;
  discard();
}

void AtomicFile::release() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree, std::memory_order_release);
  else --g_unregistered;
  done_ = true;
}

void AtomicFile::discard() {
  std::error_code ec;
  fs::remove(temp_, ec);
  if (created_dirs_) remove_created_dirs(temp_.c_str(), keep_len_);
  release();
}

void AtomicFile::fail(const std::string& why) {
  if (f_) std::fclose(f_);
  f_ = nullptr;
  if (!done_) discard();
  throw FileError("cannot write " + target_.string() + ": " + why);
}

void AtomicFile::write(const void* data, std::size_t n) {
  if (done_ || !f_) throw FileError("cannot write " + target_.string() + ": not open");
  // fwrite with a null pointer is undefined even for zero bytes (an empty NPY body).
  if (n == 0) return;
  if (std::fwrite(data, 1, n, f_) != n) fail(std::strerror(errno));
}

void AtomicFile::commit() {
  if (done_) throw FileError("cannot write " + target_.string() + ": already committed or abandoned");
  if (f_) {
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    if (!closed) fail(std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(temp_, dest_, ec);
  if (ec) fail(ec.message());
  release();
  if (fresh_) NewFiles::note(dest_, keep_len_);
}

namespace {
thread_local NewFiles* t_new_files = nullptr;
}  // namespace

NewFiles::NewFiles() : outer_(t_new_files) { t_new_files = this; }

NewFiles::~NewFiles() {
  t_new_files = outer_;
  if (kept_) return;
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
    std::error_code ec;
    // Only the plain file committed here: whatever replaced it since is someone else's.
    if (fs::is_regular_file(fs::symlink_status(it->file, ec))) fs::remove(it->file, ec);
    remove_created_dirs(it->file.c_str(), it->keep_len);
  }
}

void NewFiles::keep() {
  kept_ = true;
  if (outer_)
    for (const Made& m : made_) outer_->made_.push_back(m);
}

void NewFiles::note(const fs::path& file, std::size_t keep_len) {
  if (t_new_files) t_new_files->made_.push_back({file, keep_len});
}

void write_file_atomic(const fs::path& path, std::string_view bytes) { write_file_atomic(path, {bytes}); }

void write_file_atomic(const fs::path& path, std::initializer_list<std::string_view> parts) {
  AtomicFile f(path);
  for (std::string_view bytes : parts) f.write(bytes);
  f.commit();
}

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw FileError("cannot read " + path.string() + ": it is a folder");
  // A FIFO or a device would block the read, or never end it.
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw FileError("cannot read " + path.string() + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot read " + path.string() + (fs::exists(path, ec) ? "" : ": no such file"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string read_input_file(const fs::path& path, const std::string& option) {
  try {
    return read_file(path);
  } catch (const FileError& e) {
    throw InputError(option + ": " + e.what());
  }
}

}  // namespace crawlerlab
