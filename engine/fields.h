// Parameter structs described as tables of fields: one row per field with its name (the TOML
// key), how to reach the member, its command-line option, its help text and its range. One
// table drives reading and writing configurations, command-line options and validation, so a
// new field cannot escape any of them.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace crawlerlab {

// A parameter that fails its check: the field, and a message that starts with its name.
struct FieldError {
  std::string field;    // e.g. "suckers", "centers", "plateau_window"
  std::string message;  // e.g. "suckers must be an integer in 2..4096"
  bool empty() const { return field.empty(); }
};

// Where a field's value lives in a struct, by type.
using FieldRef = std::variant<int*, long long*, double*, bool*, std::uint64_t*>;

template <class S>
struct Field {
  std::string_view name;    // TOML key and, unless `option` says otherwise, the option --name (_ as -)
  FieldRef (*ref)(S&);      // the member this row describes
  std::string_view help;    // one line for --help
  double min = -std::numeric_limits<double>::infinity();  // inclusive bounds of the value
  double max = std::numeric_limits<double>::infinity();
  std::string_view must;    // what the check says when the value is out of bounds
  std::string_view option;  // command-line option, "" for --name; "-" for none
  bool min_open = false;    // the lower bound itself is refused
  bool max_open = false;    // the upper bound itself is refused
};

// The command-line option of a field ("--plateau-window").
template <class S>
std::string field_option(const Field<S>& f) {
  if (!f.option.empty()) return std::string(f.option);
  std::string o = "--" + std::string(f.name);
  for (auto& c : o)
    if (c == '_') c = '-';
  return o;
}

// The value of a field as a double (integers up to 2^53 exactly; enough for every check).
inline double field_number(const FieldRef& r) {
  return std::visit([](auto* p) { return static_cast<double>(*p); }, r);
}

// Checks every field of `s` against its bounds; the first failure, or an empty error.
template <class S>
FieldError check_fields(const S& s, std::span<const Field<S>> fields) {
  for (const auto& f : fields) {
    const FieldRef r = f.ref(const_cast<S&>(s));
    if (std::holds_alternative<bool*>(r)) continue;
    const double v = field_number(r);
    const bool ok = !std::isnan(v) && (f.min_open ? v > f.min : v >= f.min) && (f.max_open ? v < f.max : v <= f.max);
    if (!ok) return {std::string(f.name), std::string(f.name) + " " + std::string(f.must)};
  }
  return {};
}

// The field called `name`, or nullptr.
template <class S>
const Field<S>* find_field(std::span<const Field<S>> fields, std::string_view name) {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace crawlerlab
