// The _crawlerlab extension module; python/crawlerlab/__init__.py is its public face.
#include <pybind11/pybind11.h>

#include "python/bindings.h"

PYBIND11_MODULE(_crawlerlab, m) {
  m.doc() = "CrawlerLab's engine, learners and renderer (the C++ library, not a second implementation)";
  m.attr("__version__") = CRAWLERLAB_VERSION;  // CMakeLists.txt's project version
  crawlerlab::python::bind_engine(m);
  crawlerlab::python::bind_learning(m);
  crawlerlab::python::bind_envs(m);
#ifdef CRAWLERLAB_PYTHON_RENDER
  crawlerlab::python::bind_render(m);
#else
  m.attr("has_render") = false;
#endif
}
