// Python keyword arguments as CrawlerLab parameters: every field of the [crawler] and
// [training] tables (engine/params.cpp, learning/train_params.cpp) by its config.toml name,
// checked by the same validate() as the command line; a bad value raises ValueError naming it.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "engine/failures.h"
#include "engine/params.h"
#include "learning/train_params.h"

namespace crawlerlab::python {

// CrawlerParams with `suckers` and the [crawler] fields in `kwargs`; raises ValueError (naming
// the field) for an unknown name, a wrong type or a value out of range.
CrawlerParams crawler_params(int suckers, const pybind11::kwargs& kwargs);
// TrainParams of architecture `arch` on `suckers` suckers with `seed`, and any [crawler] or
// [training] field in `kwargs` (centers included), resolved and validated.
TrainParams train_params(const std::string& arch, int suckers, std::uint64_t seed, const pybind11::kwargs& kwargs);
// Failing suckers as simulate() and kymograph() take them: `fail` random ones redrawn every step,
// or the chosen `fail_suckers` (not both, as on the command line); raises ValueError naming them.
FailureSpec failure_spec(int fail, const std::vector<int>& fail_suckers, int suckers);
// The [crawler] fields of `p` as a dict.
pybind11::dict crawler_dict(const CrawlerParams& p);

}  // namespace crawlerlab::python
