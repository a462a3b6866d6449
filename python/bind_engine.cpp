// crawlerlab.Crawler and crawlerlab.CrawlerBatch: the engine (engine/crawler.h) from Python.
// A Crawler's arrays are read-only numpy views of the engine's own memory (no copy; valid
// while the crawler lives, and they change as it steps); a batch returns fresh arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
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
// n crawlers in groups of eight SIMD lanes (engine/crawler_lanes.h): each is, bit for bit, the
// Crawler it stands for; lanes past n in the last group idle and are never shown.
class CrawlerBatch {
 public:
  static constexpr int L = CrawlerLanes::kLanes;

  CrawlerBatch(int n, const CrawlerParams& p) : p_(p), n_(n) {
    if (n < 1) throw py::value_error("n: must be >= 1");
    groups_.reserve(static_cast<size_t>((n + L - 1) / L));
    for (int g = 0; g < (n + L - 1) / L; ++g) groups_.emplace_back(p);
    adhesion_.assign(groups_.size() * static_cast<size_t>(p.suckers * L), 0);
  }
  int size() const { return n_; }
  int suckers() const { return p_.suckers; }
  void reset() {
    for (auto& g : groups_) g.reset();
    std::fill(adhesion_.begin(), adhesion_.end(), 0);
  }
  void idle_steps(int steps) {
    py::gil_scoped_release release;
    for (auto& g : groups_) g.idle_steps(steps);
    std::fill(adhesion_.begin(), adhesion_.end(), 0);
  }
  // actions: (n, suckers) array, row i the adhesion of crawler i (nonzero = adhere).
  void step(const py::object& actions) {
    auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(actions);
    if (!a || a.ndim() != 2 || a.shape(0) != size() || a.shape(1) != p_.suckers)
      throw py::value_error("actions: expected shape (" + std::to_string(size()) + ", " + std::to_string(p_.suckers) + ")");
    const std::uint8_t* d = a.data();
    const int ns = p_.suckers;
    py::gil_scoped_release release;
    // Rows of crawlers to each group's [sucker][lane] words, a group at a time while they are
    // in cache; a last group's lanes past n stay 0 (idle).
    for (size_t g = 0; g < groups_.size(); ++g) {
      std::int64_t* w = adhesion_.data() + g * static_cast<size_t>(ns * L);
      const int lanes = std::min(L, n_ - static_cast<int>(g) * L);
      const std::uint8_t* rows = d + g * static_cast<size_t>(L * ns);
      for (int l = 0; l < lanes; ++l)
        for (int i = 0; i < ns; ++i) w[i * L + l] = rows[l * ns + i] != 0;
      groups_[g].step(w);
    }
  }
  // An (n, width) array whose row c is get(group of c, lane of c, column).
  template <class T, class Get>
  py::array_t<T> rows(int width, Get get) const {
    py::array_t<T> out({static_cast<py::ssize_t>(size()), static_cast<py::ssize_t>(width)});
    T* o = out.mutable_data();
    for (int c = 0; c < n_; ++c)
      for (int k = 0; k < width; ++k) *o++ = static_cast<T>(get(c / L, c % L, k));
    return out;
  }
  // An n-vector of get(lanes of c, lane of c).
  template <class Get>
  py::array_t<double> each(Get get) const {
    py::array_t<double> out(static_cast<py::ssize_t>(size()));
    double* o = out.mutable_data();
    for (int c = 0; c < n_; ++c) *o++ = get(groups_[static_cast<size_t>(c / L)], c % L);
    return out;
  }
  const CrawlerLanes& group(int g) const { return groups_[static_cast<size_t>(g)]; }
  // The adhesion of sucker i of lane l of group g in the last step.
  std::int64_t adhesion(int g, int l, int i) const { return adhesion_[word(g * L + l, i)]; }
  const CrawlerParams& params() const { return p_; }

 private:
  size_t word(int c, int i) const {
    return static_cast<size_t>(c / L) * static_cast<size_t>(p_.suckers * L) + static_cast<size_t>(i * L + c % L);
  }
  CrawlerParams p_;
  int n_;
  std::vector<CrawlerLanes> groups_;
  std::vector<std::int64_t> adhesion_;  // per group, [sucker][lane]
};

}  // namespace

void bind_engine(py::module_& m) {
  py::register_exception<NumericalInstability>(m, "NumericalInstability", PyExc_RuntimeError);

  py::class_<Crawler>(m, "Crawler", "A crawler: suckers joined by springs driven by a CPG wave (docs/model.md)")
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
        return b.rows<std::uint8_t>(spring_count(b.params()),
                                    [&b](int g, int l, int k) { return b.group(g).spring_bits()[k * CrawlerBatch::L + l]; });
      })
      .def_property_readonly("adhesion", [](const CrawlerBatch& b) {
        return b.rows<std::uint8_t>(b.suckers(), [&b](int g, int l, int i) { return b.adhesion(g, l, i); });
      })
      .def_property_readonly("positions", [](const CrawlerBatch& b) {
        return b.rows<double>(b.suckers(), [&b](int g, int l, int i) { return b.group(g).position(l, i); });
      })
      .def_property_readonly("center_of_mass", [](const CrawlerBatch& b) { return b.each([](const CrawlerLanes& g, int l) { return g.center_of_mass(l); }); })
      .def_property_readonly("velocity", [](const CrawlerBatch& b) { return b.each([](const CrawlerLanes& g, int l) { return g.velocity(l); }); })
      .def_property_readonly("reward", [](const CrawlerBatch& b) {
        return b.each([](const CrawlerLanes& g, int l) { return physics::reward(g.velocity(l)); });
      });
}

}  // namespace crawlerlab::python
