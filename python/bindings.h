// The parts of the _crawlerlab extension module, one per library it exposes.
#pragma once

#include <pybind11/pybind11.h>

namespace crawlerlab::python {

// Crawler, CrawlerBatch, NumericalInstability (engine/).
void bind_engine(pybind11::module_& m);
// Policies, simulate, train, run folders (learning/, store/).
void bind_learning(pybind11::module_& m);
// The C++ cores of crawlerlab.envs (python/vector_env.h).
void bind_envs(pybind11::module_& m);
// render_frame, kymograph, strip, write_video (render/); absent in a build without it.
void bind_render(pybind11::module_& m);

}  // namespace crawlerlab::python
