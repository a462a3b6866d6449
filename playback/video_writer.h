// A video spec's crawlers played and encoded to its MP4: the frame loop of `crawlerlab video`,
// shared with the Python module's write_video().
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/draw2d.h"
#include "playback/playback.h"
#include "playback/video_spec.h"

namespace crawlerlab {

// Checks the timing and size fields of `s` and that it has a crawler; throws InputError naming
// `prefix + field` (e.g. "--fps", "spec.toml: fps").
void validate_video_spec(const VideoSpec& s, const std::string& prefix);

// Plays `plays` (one panel each, in spec order) for s.seconds at s.fps, s.steps_per_frame steps
// between frames, drawing with `draw` (its context current) into s.out; `on_frame(done, total)`
// after each frame. Returns the codec used. The file appears whole or not at all.
std::string write_video(const VideoSpec& s, std::vector<std::unique_ptr<Playback>>& plays, render::Draw2D& draw,
                        const std::function<void(long long, long long)>& on_frame = {});

// As above, but the drawing layer comes from `renderer(context_started)`, called before the
// first frame. The encoder opens on a thread started before the renderer is called, once the
// renderer calls `context_started` (or has returned without calling it): beside the shaders'
// compiling and the first frame's drawing. Its threads keep the priority the caller had, so a
// renderer may lower its own thread's (and its threads') without slowing the encoder.
using Renderer = std::function<render::Draw2D&(const std::function<void()>& context_started)>;
std::string write_video(const VideoSpec& s, std::vector<std::unique_ptr<Playback>>& plays, const Renderer& renderer,
                        const std::function<void(long long, long long)>& on_frame = {});

}  // namespace crawlerlab
