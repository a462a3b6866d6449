// Parameter structs described as tables of fields: one row per field with its name (the TOML
// key), how to reach the member, its command-line option, its help text and its range. One
// table drives reading and writing configurations, command-line options and validation, so a
// new field cannot escape any of them.
#pragma once

#include <cmath>
#include <cstdio>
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

// An enumerated field of a const struct: read by name, never written.
struct ChoiceView {
  const void* member = nullptr;
  int (*get)(const void*) = nullptr;
  std::span<const std::string_view> names;  // in value order

  // The member's value as an index into names.
  int index() const { return get(member); }
  // The member's value by name.
  std::string_view name() const { return names[static_cast<size_t>(index())]; }
  // The names joined by `sep`, e.g. "shared, independent".
  std::string joined(std::string_view sep) const {
    std::string s;
    for (size_t i = 0; i < names.size(); ++i) s += (i ? std::string(sep) : "") + std::string(names[i]);
    return s;
  }
};

// An enumerated field: an enum member whose values are 0 .. names.size() - 1, read and written
// by name. get and set go through the enum's own type, never through an int alias of it.
struct ChoiceRef {
  void* member = nullptr;
  int (*get)(const void*) = nullptr;
  void (*set)(void*, int) = nullptr;
  std::span<const std::string_view> names;  // in value order

  // The same member, read only.
  ChoiceView view() const { return {member, get, names}; }
  // The member's value as an index into names.
  int index() const { return view().index(); }
  // The member's value by name.
  std::string_view name() const { return view().name(); }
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
  std::string joined(std::string_view sep) const { return view().joined(sep); }
};

// A ChoiceRef to the enum member `m`, whose values are named by `names` in order.
template <class E>
ChoiceRef choice_ref(E* m, std::span<const std::string_view> names) {
  return {m, [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); },
          [](void* p, int v) { *static_cast<E*>(p) = static_cast<E>(v); }, names};
}
// A ChoiceView of the enum member `m` of a const struct.
template <class E>
ChoiceView choice_ref(const E* m, std::span<const std::string_view> names) {
  return {m, [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); }, names};
}

// Where a field's value lives in a struct, by type.
using FieldRef = std::variant<int*, long long*, double*, bool*, std::uint64_t*, ChoiceRef>;
// Where a field's value lives in a const struct: the same, read only.
using ConstFieldRef = std::variant<const int*, const long long*, const double*, const bool*, const std::uint64_t*, ChoiceView>;

// How a row reaches its member: ref(s) is a FieldRef for a mutable `s`, a ConstFieldRef for a
// const one. Made from a generic lambda that takes the struct by `auto&` and returns the
// member's address (or choice_ref of it), so one expression gives both.
template <class S>
class FieldAccess {
 public:
  // Not explicit: a table row is written as the lambda.
  template <class F>
  constexpr FieldAccess(F)
      : mutable_([](S& s) -> FieldRef { return F{}(s); }), const_([](const S& s) -> ConstFieldRef { return F{}(s); }) {}
  FieldRef operator()(S& s) const { return mutable_(s); }
  ConstFieldRef operator()(const S& s) const { return const_(s); }

 private:
  FieldRef (*mutable_)(S&);
  ConstFieldRef (*const_)(const S&);
};

template <class S>
struct Field {
  std::string_view name;    // TOML key and, unless `option` says otherwise, the option --name (_ as -)
  FieldAccess<S> ref;       // the member this row describes: ref(s)
  std::string_view help;    // one line for --help
  double min = -std::numeric_limits<double>::infinity();  // inclusive bounds of the value
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;         // the lower bound itself is refused
  bool max_open = false;         // the upper bound itself is refused (max = inf: inf is refused)
  std::string_view option = {};  // command-line option, "" for --name; "-" for none
  std::string_view note = {};    // what a special value in the range means ("0 = suckers")
};

// An integer bound as text: the largest std::uint64_t is not a double's round number.
inline std::string bound_text(double v, bool unsigned_field) {
  if (unsigned_field && v >= 18446744073709551615.0) return std::to_string(std::numeric_limits<std::uint64_t>::max());
  return std::to_string(static_cast<long long>(v));
}

// A real bound as text: as short as it reads ("0", "0.5", "1e+09").
inline std::string real_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The range a field takes, from its bounds alone: "an integer in 2..4096", "in [0, 1)",
// "a finite number > 0", "a number > 0" (inf taken), with the note of its special value.
template <class S>
std::string field_range(const Field<S>& f, const ConstFieldRef& r) {
  std::string range;
  if (!std::holds_alternative<const double*>(r)) {
    const bool is_unsigned = std::holds_alternative<const std::uint64_t*>(r);
    range = "an integer in " + bound_text(f.min, is_unsigned) + ".." + bound_text(f.max, is_unsigned);
  } else if (std::isinf(f.max)) {
    range = std::string(f.max_open ? "a finite number " : "a number ") + (f.min_open ? "> " : ">= ") + real_text(f.min);
  } else {
    range = std::string("in ") + (f.min_open ? "(" : "[") + real_text(f.min) + ", " + real_text(f.max) +
            (f.max_open ? ")" : "]");
  }
  if (!f.note.empty()) range += " (" + std::string(f.note) + ")";
  return range;
}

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
inline double field_number(const ConstFieldRef& r) {
  return std::visit(
      [](auto p) {
        if constexpr (std::is_same_v<decltype(p), ChoiceView>) return static_cast<double>(p.index());
        else return static_cast<double>(*p);
      },
      r);
}

// Checks every field of `s` against its bounds; the first failure, or an empty error.
template <class S>
FieldError check_fields(const S& s, std::span<const Field<S>> fields) {
  for (const auto& f : fields) {
    const ConstFieldRef r = f.ref(s);
    // Flags and choices hold only valid values: parsing refuses any other.
    if (std::holds_alternative<const bool*>(r) || std::holds_alternative<ChoiceView>(r)) continue;
    const double v = field_number(r);
    const bool ok = !std::isnan(v) && (f.min_open ? v > f.min : v >= f.min) && (f.max_open ? v < f.max : v <= f.max);
    if (!ok) return {std::string(f.name), std::string(f.name) + " must be " + field_range(f, r)};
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
