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
#include <type_traits>
#include <variant>

namespace crawlerlab {

// A parameter that fails its check: the field, and a message that starts with its name.
struct FieldError {
  std::string field;    // e.g. "suckers", "centers", "plateau_window"
  std::string message;  // e.g. "suckers must be an integer in 2..4096"
  bool empty() const { return field.empty(); }
};

// An enumerated field: an enum member whose values are 0 .. names.size() - 1, read and written
// by name. get and set go through the enum's own type, never through an int alias of it.
struct ChoiceRef {
  void* member = nullptr;
  int (*get)(const void*) = nullptr;
  void (*set)(void*, int) = nullptr;
  std::span<const std::string_view> names;  // in value order

  // The member's value as an index into names.
  int index() const { return get(member); }
  // The member's value by name.
  std::string_view name() const { return names[static_cast<size_t>(index())]; }
  // Sets the value called `n`; false (and nothing set) when no value has that name.
  bool set_name(std::string_view n) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) {
        set(member, static_cast<int>(i));
        return true;
      }
    return false;
  }
  // The names joined by `sep`, e.g. "shared, independent".
  std::string joined(std::string_view sep) const {
    std::string s;
    for (size_t i = 0; i < names.size(); ++i) s += (i ? std::string(sep) : "") + std::string(names[i]);
    return s;
  }
};

// A ChoiceRef to the enum member `m`, whose values are named by `names` in order.
template <class E>
ChoiceRef choice_ref(E* m, std::span<const std::string_view> names) {
  return {m, [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); },
          [](void* p, int v) { *static_cast<E*>(p) = static_cast<E>(v); }, names};
}

// Where a field's value lives in a struct, by type.
using FieldRef = std::variant<int*, long long*, double*, bool*, std::uint64_t*, ChoiceRef>;

template <class S>
struct Field {
  std::string_view name;    // TOML key and, unless `option` says otherwise, the option --name (_ as -)
  FieldRef (*ref)(S&);      // the member this row describes
  std::string_view help;    // one line for --help
  double min = -std::numeric_limits<double>::infinity();  // inclusive bounds of the value
  double max = std::numeric_limits<double>::infinity();
  std::string_view must = {};    // what the check says when the value is out of bounds
  std::string_view option = {};  // command-line option, "" for --name; "-" for none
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
// A choice gives its index.
inline double field_number(const FieldRef& r) {
  return std::visit(
      [](auto p) {
        if constexpr (std::is_same_v<decltype(p), ChoiceRef>) return static_cast<double>(p.index());
        else return static_cast<double>(*p);
      },
      r);
}

// Checks every field of `s` against its bounds; the first failure, or an empty error.
template <class S>
FieldError check_fields(const S& s, std::span<const Field<S>> fields) {
  for (const auto& f : fields) {
    const FieldRef r = f.ref(const_cast<S&>(s));
    // Flags and choices hold only valid values: parsing refuses any other.
    if (std::holds_alternative<bool*>(r) || std::holds_alternative<ChoiceRef>(r)) continue;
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
