// How the lab's background work (live training, the greedy speed curve) runs: on threads of its
// own, or in slices of the frame loop. A browser page from a plain static host gets no shared
// memory (that needs cross-origin isolation headers) and so no threads: there the frame loop
// pumps the workers for a few milliseconds each frame. Natively, threads; tests run both.
#pragma once

namespace crawlerlab::lab {

enum class WorkerMode : int { threads = 0, frame_slices = 1 };

// The platform's mode: frame slices in the browser, threads elsewhere.
constexpr WorkerMode platform_worker_mode() {
#ifdef __EMSCRIPTEN__
  return WorkerMode::frame_slices;
#else
  return WorkerMode::threads;
#endif
}

}  // namespace crawlerlab::lab
