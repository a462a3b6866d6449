#include "python/params.h"

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "io/errors.h"
#include "store/config_toml.h"

namespace py = pybind11;

namespace crawlerlab::python {

namespace {

// A Python value as the text of one TOML value, which set_field_from_text reads as the
// command line's does (so types and ranges are checked in one place).
std::string toml_text_of(const py::handle& v, const std::string& name) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    const double d = v.cast<double>();
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    if (std::isnan(d)) return "nan";
    std::ostringstream ss;
    ss.precision(17);
    ss << d;
    std::string s = ss.str();
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
  }
  if (py::isinstance<py::str>(v)) return "\"" + v.cast<std::string>() + "\"";
  // numpy scalars and the like: their int or float value.
  const auto o = py::reinterpret_borrow<py::object>(v);
  if (py::hasattr(o, "__index__")) return py::str(py::int_(o)).cast<std::string>();
  if (py::hasattr(o, "__float__")) return toml_text_of(py::float_(o), name);
  throw py::value_error(name + ": expected a number, a bool or a string, got " + py::str(py::type::of(v)).cast<std::string>());
}

template <class S>
bool set_if_field(S& s, std::span<const Field<S>> fields, const std::string& name, const py::handle& v) {
  const Field<S>* f = find_field(fields, name);
  if (!f) return false;
  try {
    set_field_from_text(s, *f, toml_text_of(v, name), name);
  } catch (const InputError& e) {
    throw py::value_error(e.what());
  }
  return true;
}

std::string known_names() {
  std::string names;
  for (const auto& f : crawler_fields()) names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

void raise_if(const FieldError& err) {
  if (!err.empty()) throw py::value_error(err.field + ": " + err.message);
}

}  // namespace

CrawlerParams crawler_params(int suckers, const py::kwargs& kwargs) {
  CrawlerParams p;
  p.suckers = suckers;
  for (const auto& [k, v] : kwargs) {
    const std::string name = py::str(k).cast<std::string>();
    if (name == "suckers") throw py::value_error("suckers: given twice");
    if (!set_if_field(p, crawler_fields(), name, v))
      throw py::value_error(name + ": not a crawler parameter (known: " + known_names() + ")");
  }
  raise_if(validate(p));
  return p;
}

TrainParams train_params(const std::string& arch, int suckers, std::uint64_t seed, const py::kwargs& kwargs) {
  TrainParams p;
  try {
    // The name as typed, as the command line's --arch reads it.
    set_field_from_text(p, *find_field(train_fields(), "arch"), arch, "arch");
  } catch (const InputError& e) {
    throw py::value_error(e.what());
  }
  p.crawler.suckers = suckers;
  p.seed = seed;
  for (const auto& [k, v] : kwargs) {
    const std::string name = py::str(k).cast<std::string>();
    if (name == "suckers" || name == "arch" || name == "seed") throw py::value_error(name + ": given twice");
    if (!set_if_field(p.crawler, crawler_fields(), name, v) && !set_if_field(p, train_fields(), name, v))
      throw py::value_error(name + ": not a crawler or training parameter (see config.toml of a train run)");
  }
  p = resolve(p);
  raise_if(validate(p));
  return p;
}

FailureSpec failure_spec(int fail, const std::vector<int>& fail_suckers, int suckers) {
  if (fail != 0 && !fail_suckers.empty())
    throw py::value_error("fail, fail_suckers: give one of them (random failing suckers, or chosen ones)");
  if (fail < 0 || fail > suckers)
    throw py::value_error("fail: must be in 0.." + std::to_string(suckers) + " (the number of suckers), got " +
                          std::to_string(fail));
  for (size_t k = 0; k < fail_suckers.size(); ++k) {
    const int i = fail_suckers[k];
    if (i < 0 || i >= suckers)
      throw py::value_error("fail_suckers: " + std::to_string(i) + " is not a sucker of 0.." + std::to_string(suckers - 1));
    for (size_t j = 0; j < k; ++j)
      if (fail_suckers[j] == i) throw py::value_error("fail_suckers: " + std::to_string(i) + " is given twice");
  }
  FailureSpec f;
  f.random_count = fail;
  f.persistent = fail_suckers;
  return f;
}

py::dict crawler_dict(const CrawlerParams& p) {
  py::dict d;
  for (const auto& f : crawler_fields())
    std::visit(
        [&](auto m) {
          if constexpr (std::is_same_v<decltype(m), ChoiceView>) d[py::str(std::string(f.name))] = std::string(m.name());
          else d[py::str(std::string(f.name))] = *m;
        },
        f.ref(p));
  return d;
}

}  // namespace crawlerlab::python
