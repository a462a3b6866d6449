// Rendering from Python through OSMesa (render/): a crawler as an (h, w, 3) uint8 array,
// kymographs, strips and videos. One GL context per process, made at the first call.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "io/errors.h"
#include "io/output_path.h"
#include "playback/playback.h"
#include "playback/strip_writer.h"
#include "playback/video_writer.h"
#include "python/bindings.h"
#include "python/params.h"
#include "render/crawler_scene.h"
#include "render/draw2d.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/kymograph_scene.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "store/audience.h"

namespace py = pybind11;

namespace crawlerlab::python {

namespace {

struct Gl {
  render::GlContext context;
  render::Font font;
  render::Draw2D draw{font};
};

// The process's GL context, current on the calling thread.
Gl& gl() {
  static std::unique_ptr<Gl> g;
  if (!g) g = std::make_unique<Gl>();
  g->context.make_current();
  return *g;
}

// Refuses a size outside what the current context can render.
void check_size(int width, int height) {
  const int most = render::RenderTarget::max_side();
  if (width < 1 || height < 1 || width > most || height > most)
    throw py::value_error("width, height: must be in 1.." + std::to_string(most) + ", got " + std::to_string(width) + "x" +
                          std::to_string(height));
}

// A message of the shared validators ("panel-height: must be ...") with the field in Python's
// spelling: the keyword it came from ("panel_height: ..."; "size" is width and height).
std::string python_field_names(std::string message) {
  const auto colon = message.find(':');
  if (colon == std::string::npos || message.find(' ') < colon) return message;
  std::string field = message.substr(0, colon);
  if (field == "size") field = "width, height";
  std::replace(field.begin(), field.end(), '-', '_');
  return field + message.substr(colon);
}

// Runs a shared validator, raising its complaint as a ValueError in Python's names.
template <class F>
void validate_for_python(F&& validate) {
  try {
    validate();
  } catch (const InputError& e) {
    throw py::value_error(python_field_names(e.what()));
  }
}

// A top-down RGBA image as an (h, w, 3) uint8 array.
py::array_t<std::uint8_t> rgb_array(const render::Image& img) {
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(img.height), static_cast<py::ssize_t>(img.width), py::ssize_t{3}});
  std::uint8_t* o = out.mutable_data();
  for (size_t i = 0, n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height); i < n; ++i) {
    o[3 * i] = img.rgba[4 * i];
    o[3 * i + 1] = img.rgba[4 * i + 1];
    o[3 * i + 2] = img.rgba[4 * i + 2];
  }
  return out;
}

py::array_t<std::uint8_t> render_frame(const Crawler& c, int width, int height, const std::string& caption) {
  Gl& g = gl();  // before check_size: the largest side is the context's
  check_size(width, height);
  render::RenderTarget target(width, height);
  target.bind();
  render::CrawlerSceneParams sp;
  sp.caption = caption;
  sp.readouts = false;  // no history to take a mean speed from
  const render::Rect area{0, 0, static_cast<float>(width), static_cast<float>(height)};
  g.draw.begin(width, height, sp.palette.background);
  render::draw_crawler(g.draw, c, nullptr, area, render::fit_view(c.params(), area, c.center_of_mass()), sp);
  g.draw.end();
  return rgb_array(target.read_top_down());
}

// `crawlerlab kymograph` of `steps` steps, failing suckers as simulate() takes them.
py::array_t<std::uint8_t> kymograph(const std::string& policy, int suckers, long long steps, const std::string& channel,
                                    std::uint64_t seed, const py::object& out, int fail, const std::vector<int>& fail_suckers,
                                    double font_scale, const py::kwargs& kw) {
  if (steps < 1 || steps > 15000) throw py::value_error("steps: must be in 1..15000 (one pixel column per step)");
  if (auto err = render::check_font_scale(font_scale); !err.empty()) throw py::value_error("font_scale: " + err);
  if (channel != "springs" && channel != "adhesion" && channel != "both")
    throw py::value_error("channel: springs, adhesion or both, got '" + channel + "'");
  PlaybackSpec spec;
  spec.params = crawler_params(suckers, kw);
  spec.policy = policy;
  spec.seed = seed;
  spec.failures = failure_spec(fail, fail_suckers, spec.params.suckers);
  spec.audience = Audience::python;
  Playback play(spec, "");
  for (long long s = 0; s < steps; ++s) play.step();
  const Recorder& r = play.recorder();
  render::KymographParams kp;
  kp.theme = render::kymograph_theme(kp.cell_height, static_cast<float>(font_scale));
  std::vector<render::KymographChannel> channels;
  if (channel != "adhesion") channels.push_back(render::spring_channel(r, kp.palette));
  if (channel != "springs") channels.push_back(render::adhesion_channel(r, kp.palette));
  kp.title = play.caption();
  kp.dt = spec.params.dt;
  kp.t0 = r.time().front() - kp.dt;
  Gl& g = gl();
  const auto layout = render::kymograph_layout(channels, static_cast<int>(steps), kp);
  check_size(layout.width, layout.height);
  render::RenderTarget target(layout.width, layout.height);
  target.bind();
  render::draw_kymograph(g.draw, channels, static_cast<int>(steps), kp, layout);
  const render::Image img = target.read_top_down();
  if (!out.is_none()) render::write_png(py::str(out).cast<std::string>(), img);
  return rgb_array(img);
}

// `crawlerlab video --policy ... --out out` for one crawler: the same frames, encoder settings
// and bytes. Returns the codec.
std::string write_video(const std::string& out, const std::string& policy, int suckers, double seconds, int fps,
                        int width, int height, int steps_per_frame, std::uint64_t seed, const std::string& title,
                        double font_scale, const py::kwargs& kw) {
  VideoSpec s;
  s.out = out;
  s.seconds = seconds;
  s.fps = fps;
  s.width = width;
  s.height = height;
  s.steps_per_frame = steps_per_frame;
  s.title = title;
  s.font_scale = font_scale;
  PlaybackSpec c;
  c.params = crawler_params(suckers, kw);
  c.policy = policy;
  c.seed = seed;
  c.audience = Audience::python;
  s.crawlers = {c};
  validate_for_python([&] { validate_video_spec(s, ""); });
  std::vector<std::unique_ptr<Playback>> plays;
  plays.push_back(std::make_unique<Playback>(c, ""));
  prepare_output_file(s.out, "out", ".mp4");
  Gl& g = gl();
  return write_video(s, plays, g.draw);
}

// `crawlerlab strip --policy ... --out out`: the same frames, title and pixels.
py::array_t<std::uint8_t> strip(const std::string& policy, int suckers, int frames, double interval, int width,
                                int panel_height, std::uint64_t seed, const std::string& title, const py::object& out,
                                double font_scale, const py::kwargs& kw) {
  PlaybackSpec c;
  c.params = crawler_params(suckers, kw);
  c.policy = policy;
  c.seed = seed;
  c.audience = Audience::python;
  StripSpec s;
  s.frames = frames;
  s.interval = interval;
  s.strip.width = width;
  s.strip.panel_height = panel_height;
  s.strip.title = title;
  s.strip.font_scale = static_cast<float>(font_scale);
  validate_for_python([&] { validate_strip_spec(s, c.params.dt, ""); });
  Playback play(c, "");
  Gl& g = gl();
  const render::Image img = render_strip_of(play, s, g.draw);
  if (!out.is_none()) render::write_png(py::str(out).cast<std::string>(), img);
  return rgb_array(img);
}

// An (h, w, 3) uint8 array as the bytes of a PNG file (stb_image_write, as every PNG here).
py::bytes png_of(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 3 || a.shape(2) != 3 || a.shape(0) < 1 || a.shape(1) < 1)
    throw py::value_error("image: expected an (height, width, 3) uint8 array");
  render::Image img;
  img.height = static_cast<int>(a.shape(0));
  img.width = static_cast<int>(a.shape(1));
  img.rgba.resize(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4);
  const std::uint8_t* d = a.data();
  for (size_t i = 0, n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height); i < n; ++i) {
    img.rgba[4 * i] = d[3 * i];
    img.rgba[4 * i + 1] = d[3 * i + 1];
    img.rgba[4 * i + 2] = d[3 * i + 2];
    img.rgba[4 * i + 3] = 255;
  }
  return py::bytes(render::png_bytes(img));
}

}  // namespace

void bind_render(py::module_& m) {
  m.def("render_frame", &render_frame, py::arg("crawler"), py::arg("width") = 640, py::arg("height") = 240,
        py::arg("caption") = "",
        "The crawler as the video draws it: an (height, width, 3) uint8 array (OSMesa, the same bytes every run)");
  m.def("kymograph", &kymograph, py::arg("policy") = "reference-hive", py::arg("suckers") = 12, py::arg("steps") = 1200,
        py::arg("channel") = "both", py::arg("seed") = 1, py::arg("out") = py::none(), py::arg("fail") = 0,
        py::arg("fail_suckers") = std::vector<int>{}, py::arg("font_scale") = 1.0,
        "kymograph(policy, suckers=12, steps=1200, channel='both', seed=1, out=None, fail=0, fail_suckers=(), font_scale=1, "
        "**params): spring bits and adhesion over time as `crawlerlab kymograph` draws them, an (h, w, 3) uint8 array; out: "
        "also a PNG there; fail, fail_suckers: failing suckers as simulate() takes them; font_scale: as --font-scale");
  m.def("write_video", &write_video, py::arg("out"), py::arg("policy") = "reference-hive", py::arg("suckers") = 12,
        py::arg("seconds") = 10.0, py::arg("fps") = 30, py::arg("width") = 1280, py::arg("height") = 720,
        py::arg("steps_per_frame") = 5, py::arg("seed") = 1, py::arg("title") = "", py::arg("font_scale") = 1.0,
        "write_video(out, policy='reference-hive', suckers=12, seconds=10, fps=30, width=1280, height=720, "
        "steps_per_frame=5, seed=1, title='', font_scale=1, **params) -> codec: the MP4 `crawlerlab video` writes for these "
        "options");
  m.def("strip", &strip, py::arg("policy") = "reference-hive", py::arg("suckers") = 12, py::arg("frames") = 6,
        py::arg("interval") = 0.0, py::arg("width") = 1200, py::arg("panel_height") = 120, py::arg("seed") = 1,
        py::arg("title") = "", py::arg("out") = py::none(), py::arg("font_scale") = 1.0,
        "strip(policy='reference-hive', suckers=12, frames=6, interval=0, width=1200, panel_height=120, seed=1, "
        "title='', out=None, font_scale=1, **params): `crawlerlab strip`'s filmstrip, an (h, w, 3) uint8 array (interval "
        "in zeta0/kappa, 0: one CPG period); out: also its PNG");
  m.def("png_bytes", &png_of, py::arg("image"),
        "The bytes of a PNG of an (h, w, 3) uint8 array, e.g. for IPython.display.Image(data=...)");
  m.attr("has_render") = true;
}

}  // namespace crawlerlab::python
