// The GL pieces every rendering command needs: an OSMesa context, the font and the 2D layer.
#pragma once

#include <cstdlib>
#include <functional>
#include <future>
#include <memory>
#include <string>

#include "render/draw2d.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/layout_record.h"

namespace crawlerlab::cli {

// With CRAWLERLAB_LAYOUT_LOG set to a file, the boxes of every picture a command draws are
// appended to it when the command's session ends, for the overlap test
// (tests/render/layout_test.cpp); without it nothing is recorded.
struct LayoutLog {
  explicit LayoutLog(render::Draw2D& d) {
    const char* p = std::getenv("CRAWLERLAB_LAYOUT_LOG");
    if (p && *p) path = p, d.record_layout(&record);
  }
  ~LayoutLog() {
    try {
      if (!path.empty()) render::append_layout_log(path, record.pictures);
    } catch (...) {  // a diagnostic: it never fails the command
    }
  }
  LayoutLog(const LayoutLog&) = delete;
  LayoutLog& operator=(const LayoutLog&) = delete;
  std::string path;
  render::LayoutRecord record;
};

struct RenderSession {
  // `context_started`, if given, runs once the GL context has started, before the shaders
  // compile: the video command starts loading libav there (see playback/video_writer.cpp).
  explicit RenderSession(const std::function<void()>& context_started = {}) : started_(context_started) {}

 private:
  struct Notify {
    explicit Notify(const std::function<void()>& f) {
      if (f) f();
    }
  };

 public:
  // The font (the build's atlas read, CPU only) is made on a thread of its own while the GL
  // context starts, the larger part of a rendering command's start.
  std::future<std::unique_ptr<render::Font>> font_pending =
      std::async(std::launch::async, [] { return std::make_unique<render::Font>(); });
  render::GlContext context;

 private:
  Notify started_;  // members start in this order: the context, then this, then the rest

 public:
  std::unique_ptr<render::Font> font = font_pending.get();
  render::Draw2D draw{*font};
  LayoutLog layout_log{draw};
};

}  // namespace crawlerlab::cli
