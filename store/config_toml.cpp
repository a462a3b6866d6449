#include "store/config_toml.h"

#include <climits>
#include <cmath>
#include <sstream>

#include "io/atomic_file.h"

namespace crawlerlab {

template <class T>
T toml_value(const toml::node& n, const std::string& name) {
  if constexpr (std::is_same_v<T, bool>) {
    if (auto v = n.value_exact<bool>()) return *v;
    throw InputError(name + ": expected true or false");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto v = n.value_exact<std::string>()) return *v;
    throw InputError(name + ": expected a string");
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    // TOML integers are 64-bit signed; larger seeds are written as decimal strings.
    if (auto v = n.value_exact<int64_t>()) {
      if (*v < 0) throw InputError(name + ": expected an integer >= 0");
      return static_cast<std::uint64_t>(*v);
    }
    if (auto s = n.value_exact<std::string>()) {
      std::uint64_t v = 0;
      bool ok = !s->empty() && s->size() <= 20;
      for (char c : *s) {
        if (c < '0' || c > '9' || v > (UINT64_MAX - static_cast<std::uint64_t>(c - '0')) / 10) {
          ok = false;
          break;
        }
        v = v * 10 + static_cast<std::uint64_t>(c - '0');
      }
      if (ok) return v;
    }
    throw InputError(name + ": expected an integer >= 0");
  } else if constexpr (std::is_integral_v<T>) {
    if (auto v = n.value_exact<int64_t>()) {
      // No silent truncation: 4294967304 is not 8.
      if (*v < static_cast<int64_t>(std::numeric_limits<T>::min()) || *v > static_cast<int64_t>(std::numeric_limits<T>::max()))
        throw InputError(name + ": " + std::to_string(*v) + " is out of range");
      return static_cast<T>(*v);
    }
    throw InputError(name + ": expected an integer");
  } else {
    if (auto v = n.value<double>()) return *v;
    throw InputError(name + ": expected a number");
  }
}
template bool toml_value<bool>(const toml::node&, const std::string&);
template int toml_value<int>(const toml::node&, const std::string&);
template long long toml_value<long long>(const toml::node&, const std::string&);
template long toml_value<long>(const toml::node&, const std::string&);
template std::uint64_t toml_value<std::uint64_t>(const toml::node&, const std::string&);
template double toml_value<double>(const toml::node&, const std::string&);
template std::string toml_value<std::string>(const toml::node&, const std::string&);

void insert_u64(toml::table& t, std::string_view key, std::uint64_t v) {
  // TOML integers are 64-bit signed: larger values (seeds) go as decimal strings, which
  // toml_value<std::uint64_t> reads back.
  if (v <= static_cast<std::uint64_t>(INT64_MAX)) t.insert(key, static_cast<int64_t>(v));
  else t.insert(key, std::to_string(v));
}

toml::table parse_toml_file(const std::filesystem::path& path, const std::string& option) {
  const std::string text = read_input_file(path, option);
  return parse_toml_text(text, path.string(), option);
}

toml::table parse_toml_text(std::string_view text, const std::string& source, const std::string& option) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream ss;
    ss << option << ": " << source << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(ss.str());
  }
}

std::string toml_text(const toml::table& t) {
  std::ostringstream ss;
  ss << t << "\n";
  return ss.str();
}

template <class S>
void set_field(S& s, const Field<S>& f, const toml::node& node, const std::string& name) {
  std::visit(
      [&](auto m) {
        if constexpr (std::is_same_v<decltype(m), ChoiceRef>) {
          // A choice is a string among its names; anything else names the choices.
          const auto v = node.value_exact<std::string>();
          if (!v || !m.set_name(*v)) throw InputError(name + ": expected one of " + m.joined(", "));
        } else {
          *m = toml_value<std::remove_pointer_t<decltype(m)>>(node, name);
        }
      },
      f.ref(s));
}

// set_field is declared in the header: instantiated here for the two field tables (sweep grids use it).
template void set_field(CrawlerParams&, const Field<CrawlerParams>&, const toml::node&, const std::string&);
template void set_field(TrainParams&, const Field<TrainParams>&, const toml::node&, const std::string&);

template <class S>
void set_field_from_text(S& s, const Field<S>& f, const std::string& text, const std::string& option) {
  toml::table t;
  try {
    t = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    t = toml::table{{"v", text}};  // not a TOML value: let the field's type say what it expected
  }
  if (t.size() != 1 || !t.get("v")) throw InputError(option + ": cannot read '" + text + "'");
  try {
    set_field(s, f, *t.get("v"), option);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + ", got '" + text + "'");
  }
}
template void set_field_from_text(CrawlerParams&, const Field<CrawlerParams>&, const std::string&, const std::string&);
template void set_field_from_text(TrainParams&, const Field<TrainParams>&, const std::string&, const std::string&);

namespace {

template <class S>
void insert_fields(toml::table& t, const S& s, std::span<const Field<S>> fields) {
  for (const auto& f : fields) {
    std::visit(
        [&](auto m) {
          using T = std::remove_const_t<std::remove_pointer_t<decltype(m)>>;
          if constexpr (std::is_same_v<T, ChoiceView>) {
            t.insert(f.name, std::string(m.name()));
          } else if constexpr (std::is_same_v<T, std::uint64_t>) {
            insert_u64(t, f.name, *m);
          } else if constexpr (std::is_same_v<T, long long>) {
            t.insert(f.name, static_cast<int64_t>(*m));
          } else {
            t.insert(f.name, *m);
          }
        },
        f.ref(s));
  }
}

template <class S>
void apply_fields(const toml::table& t, S& s, std::span<const Field<S>> fields, const std::string& where,
                  const char* other_table, bool (*in_other)(std::string_view)) {
  for (auto&& [key, node] : t) {
    const std::string k(key.str()), name = where + "." + k;
    const Field<S>* f = find_field(fields, k);
    if (f) {
      set_field(s, *f, node, name);
      continue;
    }
    if (in_other && in_other(k)) throw InputError(name + ": unknown field here (" + k + " belongs in [" + other_table + "])");
    throw InputError(name + ": unknown field");
  }
}

bool is_crawler_field(std::string_view k) { return find_field(crawler_fields(), k) != nullptr; }
bool is_train_field(std::string_view k) { return find_field(train_fields(), k) != nullptr; }

}  // namespace

toml::table to_toml(const CrawlerParams& p) {
  toml::table t;
  insert_fields(t, p, crawler_fields());
  t.insert_or_assign("wavelength", wavelength_of(p));
  return t;
}

void apply_toml(const toml::table& t, CrawlerParams& p, const std::string& where) {
  apply_fields(t, p, crawler_fields(), where, "training", &is_train_field);
}

toml::table to_toml(const TrainParams& p) {
  toml::table t;
  insert_fields(t, p, train_fields());
  return t;
}

void apply_toml(const toml::table& t, TrainParams& p, const std::string& where) {
  apply_fields(t, p, train_fields(), where, "crawler", &is_crawler_field);
}

toml::table train_config_document(const TrainParams& p) {
  return toml::table{{"command", "train"}, {"crawler", to_toml(p.crawler)}, {"training", to_toml(p)}};
}

void apply_train_document(const toml::table& doc, TrainParams& p, const std::string& where, bool complete) {
  for (auto&& [key, node] : doc) {
    const std::string k(key.str());
    if (k == "command") {
      if (node.value_exact<std::string>() != "train") throw InputError(where + ": command: expected \"train\"");
    } else if (k == "crawler" || k == "training") {
      const toml::table* t = node.as_table();
      if (!t) throw InputError(where + ": [" + k + "] must be a table");
      if (k == "crawler") apply_toml(*t, p.crawler, "crawler");
      else apply_toml(*t, p, "training");
    } else {
      throw InputError(where + ": " + k + ": unknown table (expected [crawler] and [training])");
    }
  }
  if (complete) {
    const toml::table* t = doc["training"].as_table();
    if (!t || !t->contains("arch")) throw InputError(where + ": training.arch: missing (the architecture to train)");
    if (takes_centers(p.arch) && !t->contains("centers"))
      throw InputError(where + ": training.centers: missing (K control centres for " + std::string(arch_name(p.arch)) + ")");
  }
}

std::string option_for(const FieldError& err) {
  if (const auto* f = find_field(crawler_fields(), err.field)) return field_option(*f);
  if (const auto* f = find_field(train_fields(), err.field)) return field_option(*f);
  return "training." + err.field;
}

}  // namespace crawlerlab
