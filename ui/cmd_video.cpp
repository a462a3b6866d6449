// `crawlerlab video`: render crawlers to an MP4, from options or from a spec (videos/*.toml).
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "io/clock.h"
#include "ui/cli.h"
#include "ui/field_options.h"
#include "ui/picture_options.h"
#include "store/config_toml.h"
#include "ui/playback_options.h"
#include "ui/render_session.h"
#include "playback/video_spec.h"
#include "playback/video_writer.h"

namespace crawlerlab::cli {

namespace {

// The renderer's nice value (Linux: per thread) while the encoder works.
constexpr int kRendererNice = 5;

struct VideoOptions {
  std::string spec_file;
  PlaybackSpec crawler;
  VideoSpec video;
  std::string size = "1280x720";
  std::string title;
  double font_scale = 1;
  CLI::App* sub = nullptr;
};

bool given(const VideoOptions& o, const char* name) { return o.sub->count(name) > 0; }

VideoSpec resolve(const VideoOptions& o) {
  // An option is named as the option, before a spec's own value could be blamed for it.
  if (given(o, "--font-scale")) check_font_scale_option(o.font_scale);
  VideoSpec s;
  if (o.spec_file.empty()) {
    s = o.video;
    s.crawlers = {o.crawler};
    s.title = o.title;
    s.font_scale = o.font_scale;
    require_valid(validate(o.crawler.params));
  } else {
    // The spec describes every crawler; an option that would describe one is refused, not ignored.
    for (const char* opt : {"--policy", "--run", "--suckers", "--wavelength", "--seed", "--fail-sucker"})
      if (given(o, opt))
        throw UsageError(std::string(opt) + ": not with a spec file (the spec sets it for each crawler)");
    s = parse_video_spec(o.spec_file);
    // Options given next to a spec override it (e.g. --seconds 2 for a quick preview).
    if (given(o, "--seconds")) s.seconds = o.video.seconds;
    if (given(o, "--fps")) s.fps = o.video.fps;
    if (given(o, "--steps-per-frame")) s.steps_per_frame = o.video.steps_per_frame;
    if (given(o, "--crf")) s.crf = o.video.crf;
    if (given(o, "--out")) s.out = o.video.out;
    if (given(o, "--title")) s.title = o.title;
    if (given(o, "--font-scale")) s.font_scale = o.font_scale;
  }
  if (o.spec_file.empty() || given(o, "--size")) parse_size(o.size, "--size", s.width, s.height);
  if (o.spec_file.empty()) require_distinct(o.crawler.failures.persistent, "--fail-sucker");
  const std::string prefix = o.spec_file.empty() ? "--" : o.spec_file + ": ";
  validate_video_spec(s, prefix);
  check_video_bounds(s, prefix,
                     o.spec_file.empty() || given(o, "--steps-per-frame") ? "--steps-per-frame" : prefix + "steps_per_frame");
  return s;
}

int run_video(const VideoOptions& o) {
  const VideoSpec s = resolve(o);
  // The output place is checked before any crawler is played (their equilibration is work);
  // every crawler's policy and failures before the output folder exists.
  prepare_output_file(s.out, "--out", ".mp4");
  // Every missing run folder of a spec at once, with the command that trains them all.
  if (!o.spec_file.empty()) check_run_folders(s, o.spec_file + ": ");
  std::vector<std::unique_ptr<Playback>> plays;
  for (std::size_t i = 0; i < s.crawlers.size(); ++i)
    plays.push_back(std::make_unique<Playback>(
        s.crawlers[i], o.spec_file.empty() ? "--" : o.spec_file + ": crawler[" + std::to_string(i) + "]."));

  std::optional<RenderSession> session;
  auto renderer = [&](const std::function<void()>& context_started) -> render::Draw2D& {
    // x264's threads do most of the work and the frames queue up ahead of them, so the renderer
    // (this thread, and llvmpipe's threads, which inherit its priority when the context starts
    // them) yields the cores to the encoder, which the video's wall time waits on (the bytes do
    // not depend on it; docs/performance.md). Lowering a priority cannot be undone, but the
    // process ends with the video.
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kRendererNice);
    session.emplace(context_started);
    return session->draw;
  };
  Progress progress;
  const double t0 = now_seconds();
  long long frames = 0;
  const std::string codec = write_video(s, plays, renderer, [&](long long done, long long total) {
    frames = total;
    progress.update("video: frame " + std::to_string(done) + "/" + std::to_string(total));
  });
  const double secs = now_seconds() - t0;
  char line[256];
  std::snprintf(line, sizeof line, "video: %lld frames in %.1f s (%.0f fps)", frames, secs, frames / std::max(secs, 1e-9));
  progress.done(line);
  std::printf("wrote %s (%lld frames, %dx%d, %d fps, %s)\n", s.out.c_str(), frames, s.width, s.height, s.fps,
              codec.c_str());
  return kExitOk;
}

}  // namespace

void add_video_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<VideoOptions>();
  auto* sub = app.add_subcommand("video", "Render crawlers to an MP4 (H.264): from options, or from a spec (videos/*.toml)");
  o->sub = sub;
  sub->add_option("spec", o->spec_file, "Video spec (TOML; see videos/)")->check(CLI::ExistingFile);
  add_playback_options(sub, o->crawler);
  sub->add_option("--seconds", o->video.seconds, "Length of the video in seconds (0, 3600]")->capture_default_str();
  sub->add_option("--fps", o->video.fps, "Frames per second [1..240]")->capture_default_str();
  sub->add_option("--size", o->size, "Frame size WIDTHxHEIGHT (even numbers, 16..8192 each)")->capture_default_str();
  sub->add_option("--steps-per-frame", o->video.steps_per_frame,
                  "Simulation steps between frames [1.." + std::to_string(kMaxStepsPerFrame) + "]")
      ->capture_default_str();
  sub->add_option("--crf", o->video.crf, "x264 quality: 0 (lossless) .. 51 (worst)")->capture_default_str();
  sub->add_option("--title", o->title, "Title line above the crawlers");
  add_font_scale_option(sub, o->font_scale);
  sub->add_option("--out,-o", o->video.out, "Output MP4 file (required without a spec)")->check(non_empty_path());
  sub->callback([o, &action] { action = [o] { return run_video(*o); }; });
}

}  // namespace crawlerlab::cli
