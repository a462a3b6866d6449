// Command-line options made from the field tables (engine/fields.h): one option per field,
// with the field's help, read as a TOML value like the same field in a configuration file.
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/fields.h"
#include "store/config_toml.h"
#include "ui/cli.h"

namespace crawlerlab::cli {

// The type a field's option shows in --help.
inline std::string field_type_name(const FieldRef& r) {
  if (const auto* c = std::get_if<ChoiceRef>(&r)) return c->joined("|");
  if (std::holds_alternative<double*>(r)) return "NUMBER";
  if (std::holds_alternative<std::uint64_t*>(r)) return "UINT";
  return "INT";
}

// A field's help with its range, from the field's own bounds so that help and check cannot
// disagree: "[1..1000000]" for an integer, "(in [0, 1))" for a number; flags and choices as
// they are.
template <class S>
std::string field_help(const Field<S>& f, const FieldRef& r) {
  const bool is_unsigned = std::holds_alternative<std::uint64_t*>(r);
  if (std::holds_alternative<double*>(r)) {
    S probe{};
    return std::string(f.help) + " (" + field_range(f, f.ref(std::as_const(probe))) + ")";
  }
  if (!is_unsigned && !std::holds_alternative<int*>(r) && !std::holds_alternative<long long*>(r)) return std::string(f.help);
  return std::string(f.help) + " [" + bound_text(f.min, is_unsigned) + ".." + bound_text(f.max, is_unsigned) + "]";
}

// Option texts given on the command line, by field name.
using GivenFields = std::map<std::string, std::string>;

// Adds the option of field `f` to `sub`, also called `short_name` ("-a") when one is given;
// what the user types is kept in `given` (a boolean field becomes a flag).
template <class S>
void add_field_option(CLI::App* sub, const Field<S>& f, GivenFields& given, const std::string& short_name = {}) {
  S probe{};  // only to learn the field's type
  const std::string name(f.name);
  const std::string opt = field_option(f) + (short_name.empty() ? "" : "," + short_name);
  if (std::holds_alternative<bool*>(f.ref(probe))) {
    sub->add_flag_callback(opt, [&given, name] { given[name] = "true"; }, std::string(f.help));
  } else {
    sub->add_option_function<std::string>(opt, [&given, name](const std::string& v) { given[name] = v; },
                                          field_help(f, f.ref(probe)))
        ->type_name(field_type_name(f.ref(probe)));
  }
}

// Adds an option per field of `fields` to `sub` except those in `skip` (add_field_option).
template <class S>
void add_field_options(CLI::App* sub, std::span<const Field<S>> fields, GivenFields& given,
                       const std::set<std::string>& skip = {}) {
  for (const auto& f : fields)
    if (!skip.count(std::string(f.name)) && f.option != "-") add_field_option(sub, f, given);
}

// Adds an option for each field of `fields` named in `only`, which sets the field of `s` as it
// is parsed (the value read as a TOML value; errors name the option).
template <class S>
void add_field_options_into(CLI::App* sub, std::span<const Field<S>> fields, S& s, const std::set<std::string>& only) {
  for (const auto& f : fields) {
    if (!only.count(std::string(f.name))) continue;
    const Field<S>* field = &f;
    sub->add_option_function<std::string>(
           field_option(f), [&s, field](const std::string& v) { set_field_from_text(s, *field, v, field_option(*field)); },
           field_help(f, f.ref(s)))
        ->type_name(field_type_name(f.ref(s)));
  }
}

// Sets the fields in `given` on `s`; throws UsageError naming the option.
template <class S>
void apply_given(const GivenFields& given, std::span<const Field<S>> fields, S& s) {
  for (const auto& [name, text] : given)
    if (const Field<S>* f = find_field(fields, name)) set_field_from_text(s, *f, text, field_option(*f));
}

// Throws UsageError naming the option that sets the offending field, when there is one.
inline void require_valid(const FieldError& err) {
  if (!err.empty()) throw UsageError(option_for(err) + ": " + err.message);
}

// Checks option texts of a seed: a decimal integer of 0..2^64-1, never clamped into it.
inline CLI::Validator seed_text() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size())
          return "must be an integer in 0.." + std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" +
                 text + "'";
        return {};
      },
      "");
}

// Checks option texts of a path to write: an empty one would mean the current folder, or no
// output at all, which no one types on purpose.
inline CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "must not be empty" : ""; }, "");
}

// --lanes L of the commands that train several seeds of one configuration (sweep, reproduce,
// train --seeds): up to L of them train together in lanes (learning/trainer_lanes.h), 1 none.
inline void add_lanes_option(CLI::App* sub, int& lanes, bool& given) {
  sub->add_option_function<int>("--lanes", [&lanes, &given](int l) { lanes = l; given = true; },
                                "Seeds of one configuration trained together in SIMD lanes, each bit for bit as alone; 1 "
                                "trains every run alone [1..8] (default 8)");
}

// Throws UsageError naming --lanes unless 1 <= lanes <= 8.
inline void check_lanes_option(int lanes) {
  if (lanes < 1 || lanes > 8) throw UsageError("--lanes: must be in 1..8 (got " + std::to_string(lanes) + ")");
}

// Throws UsageError naming `option` when a value appears twice in `values` (a repeated sucker
// index is a typo, never two failures).
inline void require_distinct(const std::vector<int>& values, const std::string& option) {
  std::vector<int> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  if (auto it = std::adjacent_find(sorted.begin(), sorted.end()); it != sorted.end())
    throw UsageError(option + ": " + std::to_string(*it) + " is given twice");
}

}  // namespace crawlerlab::cli
