#include "render_fixture.h"

#include <cstdlib>
#include <memory>

#include "engine/failures.h"
#include "learning/fixed_policies.h"
#include "render/png_sink.h"

namespace crawlerlab::render::test {

Gl& gl() {
  static auto instance = std::make_unique<Gl>();
  return *instance;
}

Played play(const std::string& policy, int suckers, long long steps, std::vector<int> failing) {
  CrawlerParams p;
  p.suckers = suckers;
  Played out{Crawler(p), Recorder(p.suckers, spring_count(p))};
  auto controller = make_fixed_policy(policy, p);
  Rng rng(7);
  FailureInjector failures({0, std::move(failing)}, p.suckers);
  std::vector<std::uint8_t> adhesion(static_cast<std::size_t>(p.suckers));
  out.crawler.idle_steps(p.equilibration_steps);
  for (long long s = 0; s < steps; ++s) {
    controller->act(out.crawler, rng, adhesion);
    failures.apply(adhesion, rng);
    out.crawler.step(adhesion);
    out.recorder.record(out.crawler, failures.failing());
  }
  return out;
}

std::filesystem::path output_dir() {
  const std::filesystem::path dir = CRAWLERLAB_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir;
}

std::string check_golden(const std::string& name, const Image& img) {
  const std::string renderer = sanitized_renderer(gl().context.renderer());
  const std::filesystem::path golden = std::filesystem::path(CRAWLERLAB_GOLDEN_DIR) / renderer / (name + ".png");
  const char* update = std::getenv("CRAWLERLAB_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    write_png(golden, img);
    return {};
  }
  if (!std::filesystem::exists(golden))
    return "no golden image " + golden.string() + " for renderer '" + gl().context.renderer() +
           "'; create it with CRAWLERLAB_UPDATE_GOLDEN=1 and look at it before committing";
  const Image expected = read_png(golden);
  const ImageDiff diff = compare_images(expected, top_down(img));
  if (diff.same_size && diff.differing_pixels == 0) return {};
  const auto actual_path = output_dir() / (name + ".actual.png"), diff_path = output_dir() / (name + ".diff.png");
  write_png(actual_path, img);
  if (!diff.diff.rgba.empty()) write_png(diff_path, diff.diff);
  return name + ": " + diff.summary() + " against " + golden.string() + "; actual in " + actual_path.string() +
         (diff.diff.rgba.empty() ? "" : ", diff in " + diff_path.string());
}

}  // namespace crawlerlab::render::test
