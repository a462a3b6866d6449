// The options every picture command shares (video, kymograph, strip, reproduce): --font-scale.
#pragma once

namespace CLI {
class App;
}

namespace crawlerlab::cli {

// Adds --font-scale to `sub`, filling `scale` (text on top of the picture's size).
void add_font_scale_option(CLI::App* sub, double& scale);
// Throws a UsageError naming --font-scale when `scale` is outside the theme's range.
void check_font_scale_option(double scale);

}  // namespace crawlerlab::cli
