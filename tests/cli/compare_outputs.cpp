#include "compare_outputs.h"

#include <functional>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace crawlerlab::testing {

namespace fs = std::filesystem;

std::map<std::string, std::string> comparable(const fs::path& dir) {
  static const char* const kVolatile[] = {"seconds", "per_second", "wall", "peak_", "rss", "out", "host", "pid"};
  std::function<void(nlohmann::json&)> scrub = [&](nlohmann::json& j) {
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end();) {
        bool drop = false;
        for (const char* k : kVolatile) drop |= it.key().find(k) != std::string::npos;
        if (drop) it = j.erase(it);
        else scrub(*it++);
      }
    } else if (j.is_array()) {
      for (auto& x : j) scrub(x);
    }
  };
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    const std::string name = e.path().filename().string();
    if (name == "timings.csv" || e.path().extension() == ".md") {
      m[rel] = "(wall times)";
    } else if (name == ".lock") {
      // The writer's pid while it holds the folder, empty once released: a kill after the last
      // result but before the exit leaves it written.
      m[rel] = "(a lock)";
    } else if (e.path().extension() == ".json") {
      nlohmann::json j = nlohmann::json::parse(read_file(e.path()));
      scrub(j);
      m[rel] = j.dump();
    } else {
      m[rel] = read_file(e.path());
    }
  }
  return m;
}

}  // namespace crawlerlab::testing
