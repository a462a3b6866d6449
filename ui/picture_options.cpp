#include "ui/picture_options.h"

#include <CLI/CLI.hpp>

#include "io/csv.h"
#include "render/theme.h"
#include "ui/cli.h"

namespace crawlerlab::cli {

void add_font_scale_option(CLI::App* sub, double& scale) {
  sub->add_option("--font-scale", scale,
                  "Text size on top of the picture's own scale (sizes follow the picture's height; 1280x720 is the "
                  "reference) [" + format_num("%g", render::kMinFontScale) + ".." + format_num("%g", render::kMaxFontScale) + "]")
      ->capture_default_str();
}

void check_font_scale_option(double scale) {
  if (auto err = render::check_font_scale(scale); !err.empty()) throw UsageError("--font-scale: " + err);
}

}  // namespace crawlerlab::cli
