#include "ui/config.h"

#include <cmath>
#include <sstream>

#include "io/atomic_file.h"
#include "ui/cli.h"

namespace crawlerlab::cli {

toml::table to_toml(const CrawlerParams& p) {
  return toml::table{
      {"suckers", p.suckers},
      {"wavelength", wavelength_of(p)},
      {"omega", p.omega},
      {"amplitude_fraction", p.amplitude_fraction},
      {"kappa", p.kappa},
      {"zeta0", p.zeta0},
      {"dt", p.dt},
      {"equilibration_steps", p.equilibration_steps},
      {"mass", p.mass},
      {"adhesion_eps", p.adhesion_eps},
      {"periodic", p.periodic},
  };
}

template <class T>
T toml_value(const toml::node& n, const std::string& name) {
  if constexpr (std::is_same_v<T, bool>) {
    if (auto v = n.value_exact<bool>()) return *v;
    throw UsageError(name + ": expected true or false");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto v = n.value_exact<std::string>()) return *v;
    throw UsageError(name + ": expected a string");
  } else if constexpr (std::is_integral_v<T>) {
    if (auto v = n.value_exact<int64_t>()) return static_cast<T>(*v);
    throw UsageError(name + ": expected an integer");
  } else {
    if (auto v = n.value<double>()) return *v;
    throw UsageError(name + ": expected a number");
  }
}
template bool toml_value<bool>(const toml::node&, const std::string&);
template int toml_value<int>(const toml::node&, const std::string&);
template std::int64_t toml_value<std::int64_t>(const toml::node&, const std::string&);
template std::uint64_t toml_value<std::uint64_t>(const toml::node&, const std::string&);
template double toml_value<double>(const toml::node&, const std::string&);
template std::string toml_value<std::string>(const toml::node&, const std::string&);

void apply_toml(const toml::table& t, CrawlerParams& p, const std::string& where) {
  for (auto&& [key, node] : t) {
    const std::string k(key.str()), name = where + "." + k;
    if (k == "suckers") p.suckers = toml_value<int>(node, name);
    else if (k == "wavelength") p.wavelength = toml_value<int>(node, name);
    else if (k == "omega") p.omega = toml_value<double>(node, name);
    else if (k == "amplitude_fraction") p.amplitude_fraction = toml_value<double>(node, name);
    else if (k == "kappa") p.kappa = toml_value<double>(node, name);
    else if (k == "zeta0") p.zeta0 = toml_value<double>(node, name);
    else if (k == "dt") p.dt = toml_value<double>(node, name);
    else if (k == "equilibration_steps") p.equilibration_steps = toml_value<int>(node, name);
    else if (k == "mass") p.mass = toml_value<double>(node, name);
    else if (k == "adhesion_eps") p.adhesion_eps = toml_value<double>(node, name);
    else if (k == "periodic") p.periodic = toml_value<bool>(node, name);
    else throw UsageError(name + ": unknown field");
  }
}

toml::table parse_toml_file(const std::filesystem::path& path, const std::string& option) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const FileError& e) {
    throw UsageError(option + ": " + e.what());
  }
  try {
    return toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream ss;
    ss << option << ": " << path.string() << ":" << e.source().begin.line << ": " << e.description();
    throw UsageError(ss.str());
  }
}

std::string toml_text(const toml::table& t) {
  std::ostringstream ss;
  ss << t << "\n";
  return ss.str();
}

void require_valid(const CrawlerParams& p, const std::map<std::string, std::string>& options) {
  const std::string err = validate(p);
  if (err.empty()) return;
  // validate() starts its message with the field name; name the option that sets it.
  const std::string field = err.substr(0, err.find(' '));
  const auto it = options.find(field);
  throw UsageError((it != options.end() ? it->second : "crawler." + field) + ": " + err);
}

const std::map<std::string, std::string>& crawler_options() {
  static const std::map<std::string, std::string> m = {
      {"suckers", "--suckers"}, {"wavelength", "--wavelength"}, {"omega", "crawler.omega"},
      {"dt", "--dt"}, {"mass", "--mass"}, {"adhesion_eps", "--adhesion"},
      {"equilibration_steps", "--equilibration"}};
  return m;
}

}  // namespace crawlerlab::cli
