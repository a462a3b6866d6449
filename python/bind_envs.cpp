// The C++ cores of crawlerlab.envs (python/vector_env.h): their buffers as read-only numpy
// arrays made once (no copy per step), stepped with the GIL released. The Python classes in
// crawlerlab/envs.py and crawlerlab/vector_env.py give them Gymnasium's and PettingZoo's faces.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <memory>
#include <string>

#include "python/bindings.h"
#include "python/params.h"
#include "python/vector_env.h"

namespace py = pybind11;

namespace crawlerlab::python {

namespace {

// A read-only numpy view of `data` with `shape`, kept alive by `owner`.
template <class T>
py::array read_only(const T* data, std::vector<py::ssize_t> shape, const py::object& owner) {
  py::array_t<T> a(shape, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// "action: expected shape (...), got (...)".
std::string shape_message(const char* what, const std::string& expected, const py::array& a) {
  return std::string(what) + ": expected shape " + expected + ", got " + py::str(a.attr("shape")).cast<std::string>();
}

// Calls f(typed pointer) for an integer or bool array, else f on an int64 copy of it.
template <class F>
void with_integers(const py::array& a, F&& f) {
  const auto dt = a.dtype();
  const char kind = dt.kind();
  const auto size = dt.itemsize();
  if (kind == 'b') return f(static_cast<const bool*>(a.data()));
  if (kind == 'i') {
    if (size == 1) return f(static_cast<const std::int8_t*>(a.data()));
    if (size == 2) return f(static_cast<const std::int16_t*>(a.data()));
    if (size == 4) return f(static_cast<const std::int32_t*>(a.data()));
    if (size == 8) return f(static_cast<const std::int64_t*>(a.data()));
  }
  if (kind == 'u') {
    if (size == 1) return f(static_cast<const std::uint8_t*>(a.data()));
    if (size == 2) return f(static_cast<const std::uint16_t*>(a.data()));
    if (size == 4) return f(static_cast<const std::uint32_t*>(a.data()));
    if (size == 8) return f(static_cast<const std::uint64_t*>(a.data()));
  }
  throw py::type_error("actions: expected integers or booleans, got dtype " + py::str(static_cast<const py::handle&>(dt)).cast<std::string>());
}

// An array of the argument: numpy arrays as they are, anything else (lists) as int64.
py::array as_array(const py::object& x) {
  if (py::isinstance<py::array>(x)) return py::reinterpret_borrow<py::array>(x);
  return py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(x);
}

// CrawlerEnv's core: one crawler, its observation double-buffered.
class SingleEnvCore {
 public:
  SingleEnvCore(const CrawlerParams& p, long long max_steps)
      : env_(p, max_steps), adhesion_(static_cast<size_t>(env_.crawler().suckers()), 0) {}

  // Makes the two observation views once the Python object exists.
  void bind(const py::object& self) {
    const auto springs = static_cast<py::ssize_t>(env_.crawler().springs());
    for (int b = 0; b < 2; ++b) obs_[static_cast<size_t>(b)] = read_only(env_.observation(b), {springs}, self);
  }
  py::array reset() { return view(env_.reset()); }
  // (observation, reward, terminated = False, truncated, info): Gymnasium's step in one call.
  py::tuple step(const py::object& action) {
    const py::array a = as_array(action);
    const int ns = env_.crawler().suckers();
    if (a.ndim() != 1 || a.shape(0) != ns) throw py::value_error(shape_message("action", "(" + std::to_string(ns) + ",)", a));
    std::uint8_t* adhesion = adhesion_.data();
    const auto stride = a.strides(0) / static_cast<py::ssize_t>(a.itemsize());
    with_integers(a, [&](auto* v) {
      for (int i = 0; i < ns; ++i) adhesion[i] = v[i * stride] != 0;
    });
    const std::int8_t* obs = env_.step(adhesion);
    return py::make_tuple(view(obs), env_.reward(), false, env_.truncated(), info());
  }
  // The episode's speed, centre of mass, time and steps (every step's info).
  py::dict info() const {
    py::dict d;
    d["speed"] = env_.speed();
    d["center_of_mass"] = env_.crawler().center_of_mass();
    d["time"] = env_.crawler().time();
    d["steps"] = env_.steps();
    return d;
  }
  const SingleEnv& env() const { return env_; }

 private:
  py::array view(const std::int8_t* data) const { return obs_[data == env_.observation(0) ? 0 : 1]; }
  SingleEnv env_;
  std::vector<std::uint8_t> adhesion_;
  std::array<py::array, 2> obs_;
};

// CrawlerVectorEnv's core.
class VectorEnvCore {
 public:
  VectorEnvCore(int n, const CrawlerParams& p, EnvView view, int centers, long long max_steps)
      : env_(n, p, view, centers, max_steps) {}

  void bind(const py::object& self) {
    const auto n = static_cast<py::ssize_t>(env_.num_envs()), w = static_cast<py::ssize_t>(env_.observation_width());
    for (int b = 0; b < 2; ++b) {
      const auto i = static_cast<size_t>(b);
      obs_[i] = env_.view() == EnvView::central ? read_only(env_.bit_observations(b), {n, w}, self)
                                                : read_only(env_.state_observations(b), {n, w}, self);
      rewards_[i] = read_only(env_.rewards(b), {n}, self);
      truncations_[i] = read_only(env_.truncations(b), {n}, self);
    }
    terminations_storage_ = std::make_unique<bool[]>(static_cast<size_t>(n));
    terminations_ = read_only(terminations_storage_.get(), {n}, self);
  }
  py::array reset() {
    {
      py::gil_scoped_release release;
      env_.reset();
    }
    started_ = true;
    return obs_[static_cast<size_t>(env_.current())];
  }
  // (observations, rewards, terminations, truncations, infos): the arrays of the buffer just
  // written; infos holds "speed" (and Gymnasium's "_speed" mask) on a step that truncates.
  py::tuple step(const py::object& actions) {
    if (!started_) throw py::value_error("step: call reset() first");
    const py::array a = as_array(actions);
    const int n = env_.num_envs(), w = env_.action_width();
    if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != w || a.strides(1) != static_cast<py::ssize_t>(a.itemsize()) ||
        a.strides(0) % static_cast<py::ssize_t>(a.itemsize()) != 0)
      throw py::value_error(shape_message("actions", "(" + std::to_string(n) + ", " + std::to_string(w) + ") with contiguous rows", a));
    const long long stride = a.strides(0) / static_cast<py::ssize_t>(a.itemsize());
    with_integers(a, [&](auto* v) {
      py::gil_scoped_release release;
      env_.step(v, stride);
    });
    const auto b = static_cast<size_t>(env_.current());
    py::dict infos;
    if (env_.truncated()) {
      infos["speed"] = speeds();
      py::array_t<bool> all(static_cast<py::ssize_t>(env_.num_envs()));
      std::fill_n(all.mutable_data(), env_.num_envs(), true);
      infos["_speed"] = all;
    }
    return py::make_tuple(obs_[b], rewards_[b], terminations_, truncations_[b], infos);
  }
  py::array_t<double> speeds() const {
    py::array_t<double> out(static_cast<py::ssize_t>(env_.num_envs()));
    env_.speeds(out.mutable_data());
    return out;
  }
  const VectorEnv& env() const { return env_; }

 private:
  VectorEnv env_;
  std::array<py::array, 2> obs_, rewards_, truncations_;
  std::unique_ptr<bool[]> terminations_storage_;  // all false: the crawler never terminates
  py::array terminations_;
  bool started_ = false;
};

}  // namespace

void bind_envs(py::module_& m) {
  py::class_<SingleEnvCore>(m, "_SingleEnvCore", "CrawlerEnv's stepping (crawlerlab.envs.CrawlerEnv)")
      .def(py::init([](int suckers, long long max_steps, const py::kwargs& kw) {
             return std::make_unique<SingleEnvCore>(crawler_params(suckers, kw), max_steps);
           }),
           py::arg("suckers"), py::arg("max_steps"))
      .def("_bind", [](py::object self) { self.cast<SingleEnvCore&>().bind(self); })
      .def("reset", &SingleEnvCore::reset, "Initial condition and equilibration; the observation")
      .def("step", &SingleEnvCore::step, py::arg("action"), "(obs, reward, False, truncated, info)")
      .def("info", &SingleEnvCore::info)
      .def_property_readonly("crawler", [](const SingleEnvCore& c) -> const Crawler& { return c.env().crawler(); },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("steps", [](const SingleEnvCore& c) { return c.env().steps(); })
      .def_property_readonly("speed", [](const SingleEnvCore& c) { return c.env().speed(); })
      .def_property_readonly("max_steps", [](const SingleEnvCore& c) { return c.env().max_steps(); });

  py::class_<VectorEnvCore>(m, "_VectorEnvCore", "CrawlerVectorEnv's stepping (crawlerlab.envs.CrawlerVectorEnv)")
      .def(py::init([](int n, int suckers, const std::string& view, int centers, long long max_steps, const py::kwargs& kw) {
             return std::make_unique<VectorEnvCore>(n, crawler_params(suckers, kw), env_view_from_name(view), centers, max_steps);
           }),
           py::arg("num_envs"), py::arg("suckers"), py::arg("view"), py::arg("centers"), py::arg("max_steps"))
      .def("_bind", [](py::object self) { self.cast<VectorEnvCore&>().bind(self); })
      .def("reset", &VectorEnvCore::reset)
      .def("step", &VectorEnvCore::step, py::arg("actions"))
      .def("speeds", &VectorEnvCore::speeds, "vbar of each environment since its episode started")
      .def("crawler", [](const VectorEnvCore& c, int e) { return c.env().crawler(e); }, py::arg("env"),
           "Environment env's crawler now, as a new Crawler")
      .def_property_readonly("num_envs", [](const VectorEnvCore& c) { return c.env().num_envs(); })
      .def_property_readonly("observation_width", [](const VectorEnvCore& c) { return c.env().observation_width(); })
      .def_property_readonly("action_width", [](const VectorEnvCore& c) { return c.env().action_width(); })
      .def_property_readonly("group", [](const VectorEnvCore& c) { return c.env().group(); })
      .def_property_readonly("centers", [](const VectorEnvCore& c) { return c.env().centers(); })
      .def_property_readonly("springs", [](const VectorEnvCore& c) { return spring_count(c.env().params()); })
      .def_property_readonly("steps", [](const VectorEnvCore& c) { return c.env().steps(); })
      .def_property_readonly("params", [](const VectorEnvCore& c) { return crawler_dict(c.env().params()); });
}

}  // namespace crawlerlab::python
