// crawlerlab.Crawler and crawlerlab.CrawlerBatch: the engine (engine/crawler.h) from Python.
// A Crawler's arrays are read-only numpy views of the engine's own memory (no copy; valid
// while the crawler lives, and they change as it steps); a batch returns fresh arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/speed.h"
#include "python/bindings.h"
#include "python/params.h"

namespace py = pybind11;

namespace crawlerlab::python {

namespace {

// A read-only 1-D numpy view of `data` whose lifetime is tied to `owner`.
template <class T>
py::array_t<T> view(std::span<const T> data, const py::object& owner) {
  py::array_t<T> a({static_cast<py::ssize_t>(data.size())}, {static_cast<py::ssize_t>(sizeof(T))}, data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The adhesion argument of step(): a 1-D array of `n` values, nonzero = adhere.
py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> adhesion_arg(const py::object& a, int n) {
  auto arr = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!arr || arr.ndim() != 1 || arr.shape(0) != n)
    throw py::value_error("adhesion: expected " + std::to_string(n) + " values (one per sucker), got shape " +
                          py::str(py::array::ensure(a).attr("shape")).cast<std::string>());
  return arr;
}

// n crawlers of the same parameters, stepped together with the GIL released.
class CrawlerBatch {
 public:
  CrawlerBatch(int n, const CrawlerParams& p) : p_(p) {
    if (n < 1) throw py::value_error("n: must be >= 1");
    crawlers_.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) crawlers_.emplace_back(p);
  }
  int size() const { return static_cast<int>(crawlers_.size()); }
  int suckers() const { return p_.suckers; }
  void reset() {
    for (auto& c : crawlers_) c.reset();
  }
  void idle_steps(int steps) {
    py::gil_scoped_release release;
    for (auto& c : crawlers_) c.idle_steps(steps);
  }
  // actions: (n, suckers) array, row i the adhesion of crawler i.
  void step(const py::object& actions) {
    auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(actions);
    if (!a || a.ndim() != 2 || a.shape(0) != size() || a.shape(1) != p_.suckers)
      throw py::value_error("actions: expected shape (" + std::to_string(size()) + ", " + std::to_string(p_.suckers) + ")");
    const std::uint8_t* d = a.data();
    const size_t ns = static_cast<size_t>(p_.suckers);
    py::gil_scoped_release release;
    for (size_t i = 0; i < crawlers_.size(); ++i) crawlers_[i].step({d + i * ns, ns});
  }
  template <class T, class Get>
  py::array_t<T> rows(int width, Get get) const {
    py::array_t<T> out({static_cast<py::ssize_t>(size()), static_cast<py::ssize_t>(width)});
    T* o = out.mutable_data();
    for (const auto& c : crawlers_) {
      const auto s = get(c);
      std::copy(s.begin(), s.end(), o);
      o += width;
    }
    return out;
  }
  template <class Get>
  py::array_t<double> each(Get get) const {
    py::array_t<double> out(static_cast<py::ssize_t>(size()));
    double* o = out.mutable_data();
    for (const auto& c : crawlers_) *o++ = get(c);
    return out;
  }
  const Crawler& at(int i) const {
    if (i < 0 || i >= size()) throw py::index_error("crawler " + std::to_string(i) + " of " + std::to_string(size()));
    return crawlers_[static_cast<size_t>(i)];
  }
  const CrawlerParams& params() const { return p_; }

 private:
  CrawlerParams p_;
  std::vector<Crawler> crawlers_;
};

}  // namespace

void bind_engine(py::module_& m) {
  py::register_exception<NumericalInstability>(m, "NumericalInstability", PyExc_RuntimeError);

  py::class_<Crawler>(m, "Crawler", "A crawler: suckers joined by springs driven by a CPG wave (MODEL.md)")
      .def(py::init([](int suckers, const py::kwargs& kw) { return std::make_unique<Crawler>(crawler_params(suckers, kw)); }),
           py::arg("suckers") = 12,
           "Crawler(suckers=12, **params): any [crawler] field of config.toml (wavelength, mass, adhesion_eps, periodic, dt, ...)")
      .def("reset", &Crawler::reset, "Back to rest at t = 0, nothing adhering")
      .def("step",
           [](Crawler& c, const py::object& adhesion) {
             const auto a = adhesion_arg(adhesion, c.suckers());
             c.step({a.data(), static_cast<size_t>(c.suckers())});
           },
           py::arg("adhesion"), "One time step with these adhesions (a uint8 array of suckers values, nonzero = adhere)")
      .def("idle_steps", &Crawler::idle_steps, py::arg("steps"), "Steps with no sucker adhering (the equilibration)")
      .def_property_readonly("suckers", &Crawler::suckers)
      .def_property_readonly("springs", &Crawler::springs)
      .def_property_readonly("time", &Crawler::time)
      .def_property_readonly("step_count", &Crawler::step_count)
      .def_property_readonly("params", [](const Crawler& c) { return crawler_dict(c.params()); },
                             "The crawler's parameters as a dict ([crawler] fields)")
      .def_property_readonly("positions", [](py::object self) { return view(self.cast<const Crawler&>().positions(), self); },
                             "Sucker positions (a read-only view: it changes as the crawler steps)")
      .def_property_readonly("velocities", [](py::object self) { return view(self.cast<const Crawler&>().velocities(), self); },
                             "Sucker velocities (damped dynamics; zeros when overdamped)")
      .def_property_readonly("spring_bits", [](py::object self) { return view(self.cast<const Crawler&>().spring_bits(), self); },
                             "1 where a spring is elongated beyond its rest length (the observation)")
      .def_property_readonly("adhesion", [](py::object self) { return view(self.cast<const Crawler&>().adhesion(), self); },
                             "Adhesion of each sucker in the last step")
      .def_property_readonly("rest_lengths", [](py::object self) { return view(self.cast<const Crawler&>().rest_lengths(), self); },
                             "The CPG rest length of each spring now")
      .def_property_readonly("center_of_mass", &Crawler::center_of_mass)
      .def_property_readonly("velocity", &Crawler::velocity, "Centre-of-mass velocity of the last step")
      .def_property_readonly("reward", &Crawler::reward, "The learners' reward of the last step (velocity, or -1 when <= 0)")
      .def("crawling_speed",
           [](const Crawler& c, double cm_start, double cm_end, long long steps) {
             return crawling_speed(c.params(), cm_start, cm_end, steps);
           },
           py::arg("cm_start"), py::arg("cm_end"), py::arg("steps"),
           "vbar = (cm_end - cm_start) / (steps dt) / x0: the speed every figure reports");

  py::class_<CrawlerBatch>(m, "CrawlerBatch", "n independent crawlers of the same parameters, stepped together")
      .def(py::init([](int n, int suckers, const py::kwargs& kw) { return std::make_unique<CrawlerBatch>(n, crawler_params(suckers, kw)); }),
           py::arg("n"), py::arg("suckers") = 12, "CrawlerBatch(n, suckers=12, **params)")
      .def("__len__", &CrawlerBatch::size)
      .def_property_readonly("suckers", &CrawlerBatch::suckers)
      .def("reset", &CrawlerBatch::reset)
      .def("idle_steps", &CrawlerBatch::idle_steps, py::arg("steps"))
      .def("step", &CrawlerBatch::step, py::arg("actions"), "One step of every crawler: actions of shape (n, suckers)")
      .def_property_readonly("spring_bits", [](const CrawlerBatch& b) {
        return b.rows<std::uint8_t>(spring_count(b.params()), [](const Crawler& c) { return c.spring_bits(); });
      })
      .def_property_readonly("adhesion", [](const CrawlerBatch& b) {
        return b.rows<std::uint8_t>(b.suckers(), [](const Crawler& c) { return c.adhesion(); });
      })
      .def_property_readonly("positions", [](const CrawlerBatch& b) {
        return b.rows<double>(b.suckers(), [](const Crawler& c) { return c.positions(); });
      })
      .def_property_readonly("center_of_mass", [](const CrawlerBatch& b) { return b.each([](const Crawler& c) { return c.center_of_mass(); }); })
      .def_property_readonly("velocity", [](const CrawlerBatch& b) { return b.each([](const Crawler& c) { return c.velocity(); }); })
      .def_property_readonly("reward", [](const CrawlerBatch& b) { return b.each([](const Crawler& c) { return c.reward(); }); });
}

}  // namespace crawlerlab::python
