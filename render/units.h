// The names of units in pictures, one each, as docs/model.md names them ("Geometry and units").
#pragma once

namespace crawlerlab::render {

// The model's unit of time: every time label and axis says it.
inline constexpr const char* kTimeUnit = "zeta0/kappa";
// Speeds (vbar) in these units.
inline constexpr const char* kSpeedUnit = "x0 per zeta0/kappa";

}  // namespace crawlerlab::render
