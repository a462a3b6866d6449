#include "runner/sweep_jobs.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <thread>

#include "io/errors.h"
#include "io/file_lock.h"
#include "store/folder_kind.h"
#include "store/sweep.h"

namespace crawlerlab {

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

bool run_sweep_local(const std::filesystem::path& dir, const SweepGrid& g, const std::vector<int>& order, int jobs,
                     const SweepHooks& hooks, int lanes) {
  struct Item {
    std::vector<int> runs;
    bool wait;
  };
  // A child's process: the runs it trains, and the pipe it writes one outcome byte a run into.
  struct Child {
    std::vector<int> runs;
    int pipe = -1;
  };
  std::deque<Item> queue;
  for (auto& b : lane_batches(g, order, lanes, jobs)) queue.push_back({std::move(b), false});
  std::map<pid_t, Child> running;
  const pid_t parent = ::getpid();
  bool stopped = false, told_children = false;
  auto stop_requested = [&] { return hooks.should_stop && hooks.should_stop(); };
  while (true) {
    if (!stopped && stop_requested()) stopped = true;
    while (!stopped && static_cast<int>(running.size()) < jobs && !queue.empty()) {
      const Item it = queue.front();
      queue.pop_front();
      int fds[2];
      if (::pipe(fds) != 0) throw FileError(std::string("pipe: ") + std::strerror(errno));
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = ::fork();
      if (pid < 0) {
        const int err = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        throw FileError(std::string("fork: ") + std::strerror(err));
      }
      if (pid == 0) {
        // The child dies with the sweep: a killed sweep leaves no orphan training on.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        ::close(fds[0]);
        if (::getppid() != parent) ::_exit(kChildInterrupted);
        std::vector<const SweepRun*> runs;
        for (int r : it.runs) runs.push_back(&g.runs[static_cast<size_t>(r)]);
        const std::vector<RunOutcome> o = execute_sweep_runs(dir, runs, it.wait, hooks.should_stop, lanes);
        std::string codes;
        for (const auto& x : o) codes.push_back(static_cast<char>(child_code(x.result)));
        // A few bytes into an empty pipe: written whole, before the child exits.
        const bool sent = ::write(fds[1], codes.data(), codes.size()) == static_cast<ssize_t>(codes.size());
        std::fflush(stderr);
        ::_exit(sent ? kChildTrained : kChildFailed);
      }
      ::close(fds[1]);
      running[pid] = {it.runs, fds[0]};
      if (hooks.on_start) hooks.on_start(it.runs);
    }
    if (running.empty() && (queue.empty() || stopped)) break;
    if (stopped && !told_children) {
      // A sweep stopped by SIGTERM (a batch system's time limit) lets every run checkpoint.
      for (const auto& [pid, child] : running) ::kill(pid, SIGTERM);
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
    const Child child = at->second;
    running.erase(at);
    // The outcome codes the child sent, one a run; fewer where it died before sending them.
    std::string codes(child.runs.size(), '\0');
    const ssize_t got = ::read(child.pipe, codes.data(), codes.size());
    ::close(child.pipe);
    const size_t sent = got > 0 ? static_cast<size_t>(got) : 0;
    for (size_t i = 0; i < child.runs.size(); ++i) {
      const int run = child.runs[i];
      const SweepRun& r = g.runs[static_cast<size_t>(run)];
      RunOutcome o;
      if (i < sent && WIFEXITED(status) && WEXITSTATUS(status) == kChildTrained) {
        switch (codes[i]) {
          case kChildTrained: o.result = RunOutcome::Result::trained; break;
          case kChildComplete: o.result = RunOutcome::Result::complete; break;
          case kChildBusy: o.result = RunOutcome::Result::busy; break;
          case kChildInterrupted: o.result = RunOutcome::Result::interrupted; break;
          default: {
            o.result = RunOutcome::Result::failed;
            o.error = recorded_error(dir, r.name);
            if (o.error.empty()) o.error = "failed (no error recorded)";
          }
        }
      } else if (WIFEXITED(status)) {
        o.result = WEXITSTATUS(status) == kChildInterrupted ? RunOutcome::Result::interrupted : RunOutcome::Result::failed;
        if (o.result == RunOutcome::Result::failed) {
          o.error = recorded_error(dir, r.name);
          if (o.error.empty()) o.error = "exit code " + std::to_string(WEXITSTATUS(status));
        }
      } else {
        o.result = RunOutcome::Result::failed;
        o.error = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
        const std::filesystem::path run_lock = sweep_run_dir(dir, r) / kLockFile;
        if (std::filesystem::is_directory(sweep_run_dir(dir, r)) && !lock_held_elsewhere(run_lock))
          record_run_failed(dir, r, o.error);
      }
      if (o.result == RunOutcome::Result::busy) {
        // Another invocation trains it: do the rest first, then wait for it to finish there.
        queue.push_back({{run}, true});
        continue;
      }
      if (hooks.on_outcome) hooks.on_outcome(run, o);
    }
  }
  return !stopped;
}

}  // namespace crawlerlab
