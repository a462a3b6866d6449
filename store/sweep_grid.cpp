#include "store/sweep_grid.h"

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "io/atomic_file.h"
#include "store/config_toml.h"
#include "store/run_folder.h"
#include "store/run_naming.h"

namespace crawlerlab {

namespace {

bool is_crawler_field(std::string_view k) { return find_field(crawler_fields(), k) != nullptr; }
// The fields a grid may vary: every field of a run's config.toml but its seed, which the sweep derives.
bool is_grid_field(std::string_view k) {
  return is_crawler_field(k) || (k != "seed" && find_field(train_fields(), k) != nullptr);
}

bool is_scalar(const toml::node& n) { return !n.is_array() && !n.is_table(); }

// A value given for field `field` at `where` (e.g. "sweep.runs[2].mass").
struct Given {
  std::string field, where;
  const toml::node* node = nullptr;
};

void set_grid_field(TrainParams& p, const Given& g) {
  if (const auto* f = find_field(crawler_fields(), g.field)) {
    set_field(p.crawler, *f, *g.node, g.where);
  } else if (const auto* t = find_field(train_fields(), g.field)) {
    set_field(p, *t, *g.node, g.where);
  }
}

std::string point_text(const Given& g) {
  std::ostringstream ss;
  g.node->visit([&ss](const auto& v) { ss << v; });
  return ss.str();
}

// The chance that an attempt of architecture `k` finds no plateau and the run retries: the share
// of attempts that retried in the 434 runs of the 10-seed ensemble under the paper's protocol
// (REPRODUCTION.md). The hive retries most, central never.
double retry_chance(ArchKind k) {
  switch (k) {
    case ArchKind::hive: return 0.65;
    case ArchKind::distributed: return 0.35;
    case ArchKind::cc: return 0.38;
    case ArchKind::cc_hive: return 0.33;
    case ArchKind::central: return 0.0;
  }
  return 0.0;
}

}  // namespace

double run_cost(const TrainParams& p) {
  // Attempt a (from 0) plays episodes a * retry_extra_steps longer, and is reached when every
  // attempt before it found no plateau. An attempt that converges stops a little before
  // max_episodes (about 1400 of 1500 in the paper's protocol), which is counted as all of them.
  const double q = retry_chance(p.arch);
  double learn = 0, reached = 1;
  for (int a = 0; a < p.max_attempts; ++a) {
    learn += reached * static_cast<double>(p.max_episodes) *
             static_cast<double>(p.steps_per_episode + static_cast<long long>(a) * p.retry_extra_steps);
    reached *= q;
  }
  learn += static_cast<double>(p.exploration_episodes) * static_cast<double>(p.exploration_steps);
  const double eval = static_cast<double>(p.exploration_episodes + 1) *
                      static_cast<double>(p.eval_steps + p.crawler.equilibration_steps);
  // A step costs about the same per sucker in every architecture, whatever the size of its
  // tables: they touch a few rows each step, so the caches hold what they use.
  return (learn + eval) * p.crawler.suckers;
}

SweepGrid parse_sweep_grid(std::string_view text, const std::string& name) {
  toml::table doc;
  try {
    doc = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    std::ostringstream ss;
    ss << name << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(ss.str());
  }
  for (auto&& [key, node] : doc) {
    const std::string k(key.str());
    if (k != "sweep" && k != "crawler" && k != "training")
      throw InputError(name + ": " + k + ": unknown table (expected [sweep], [crawler] and [training])");
    if (!node.is_table()) throw InputError(name + ": " + k + ": must be a table ([" + k + "])");
  }
  const toml::table* sweep = doc["sweep"].as_table();
  if (!sweep) throw InputError(name + ": sweep: missing (the [sweep] table lists the values to sweep)");

  // What every run shares: [crawler] and [training], scalars only.
  TrainParams base;
  std::set<std::string> shared;  // "crawler.x" / "training.x" given in those tables
  for (const char* table : {"crawler", "training"}) {
    const toml::table* t = doc[table].as_table();
    if (!t) continue;
    for (auto&& [key, node] : *t) {
      const std::string k(key.str()), where = std::string(table) + "." + k;
      if (!is_scalar(node)) throw InputError(where + ": a list where a scalar is required (lists go in [sweep], as grid axes)");
      if (k == "seed") throw InputError(where + ": not in a sweep (each run's seed derives from sweep.base_seed and its point)");
      shared.insert(where);
    }
    if (std::string(table) == "crawler") apply_toml(*t, base.crawler, "crawler");
    else apply_toml(*t, base, "training");
  }

  SweepGrid grid;
  std::set<std::string> common;                    // common_seeds: fields left out of the seeds
  std::vector<Given> scalars;                      // [sweep] scalars: every point
  std::vector<std::pair<std::string, std::vector<const toml::node*>>> axes;  // [sweep] lists
  std::vector<std::vector<Given>> explicit_points; // runs = [...]
  bool have_runs = false;
  for (auto&& [key, node] : *sweep) {
    const std::string k(key.str()), where = "sweep." + k;
    if (k == "seeds") {
      const long long s = toml_value<long long>(node, where);
      if (s < 1 || s > static_cast<long long>(kMaxSweepRuns)) throw InputError(where + ": must be an integer in 1.." + std::to_string(kMaxSweepRuns));
      grid.seeds = static_cast<int>(s);
    } else if (k == "base_seed") {
      grid.base_seed = toml_value<std::uint64_t>(node, where);
    } else if (k == "seed") {
      throw InputError(where + ": not in a sweep (use seeds = S and base_seed: each run's seed derives from them and its point)");
    } else if (k == "common_seeds") {
      const toml::array* a = node.as_array();
      if (!a) throw InputError(where + ": expected a list of field names, e.g. common_seeds = [\"exploration_alpha\"]");
      for (size_t i = 0; i < a->size(); ++i) {
        const std::string at = where + "[" + std::to_string(i) + "]";
        const auto* f = (*a)[i].as_string();
        if (!f) throw InputError(at + ": expected a field name");
        const std::string field = f->get();
        if (!is_grid_field(field)) throw InputError(at + ": " + field + ": unknown field");
        if (field == "arch" || field == "suckers" || field == "centers" || field == "wavelength")
          throw InputError(at + ": " + field + " is always part of a run's seed");
        if (!common.insert(field).second) throw InputError(at + ": " + field + " is given twice");
      }
    } else if (k == "runs") {
      const toml::array* a = node.as_array();
      if (!a) throw InputError(where + ": expected a list of points, e.g. runs = [{arch = \"hive\", suckers = 12}]");
      if (a->empty()) throw InputError(where + ": an empty list (the grid would have no runs)");
      have_runs = true;
      for (size_t i = 0; i < a->size(); ++i) {
        const std::string at = where + "[" + std::to_string(i) + "]";
        const toml::table* t = (*a)[i].as_table();
        if (!t) throw InputError(at + ": expected a table of fields, e.g. {arch = \"hive\", suckers = 12}");
        std::vector<Given> point;
        for (auto&& [fk, fnode] : *t) {
          const std::string f(fk.str());
          if (!is_grid_field(f)) throw InputError(at + "." + f + (f == "seed" ? ": not in a sweep (seeds derive from base_seed)" : ": unknown field"));
          if (!is_scalar(fnode)) throw InputError(at + "." + f + ": a list where a scalar is required");
          point.push_back({f, at + "." + f, &fnode});
        }
        explicit_points.push_back(std::move(point));
      }
    } else if (!is_grid_field(k)) {
      throw InputError(where + ": unknown field");
    } else if (const toml::array* a = node.as_array()) {
      if (a->empty()) throw InputError(where + ": an empty list (the grid would have no runs)");
      std::vector<const toml::node*> values;
      std::set<std::string> texts;
      for (const auto& v : *a) {
        if (!is_scalar(v)) throw InputError(where + ": expected a list of values");
        // The same value twice would be one point trained once: a typo, never meant.
        if (!texts.insert(point_text({k, where, &v})).second)
          throw InputError(where + ": " + point_text({k, where, &v}) + " is given twice");
        values.push_back(&v);
      }
      axes.emplace_back(k, std::move(values));
    } else if (node.is_table()) {
      throw InputError(where + ": expected a value or a list of values");
    } else {
      scalars.push_back({k, where, &node});
    }
  }
  for (const auto& point : explicit_points)
    for (const auto& g : point)
      for (const auto& [axis, values] : axes)
        if (axis == g.field) throw InputError(g.where + ": also a list in [sweep] (give it in one place)");
  // A [sweep] value would override the shared table's without a word: one place per field.
  auto shared_at = [&](const std::string& field) {
    const std::string at = (is_crawler_field(field) ? "crawler." : "training.") + field;
    return shared.count(at) ? at : std::string();
  };
  for (const auto& [axis, values] : axes)
    if (const std::string at = shared_at(axis); !at.empty())
      throw InputError("sweep." + axis + ": also given as " + at + " (give it in one place)");
  for (const auto& g : scalars)
    if (const std::string at = shared_at(g.field); !at.empty())
      throw InputError(g.where + ": also given as " + at + " (give it in one place)");
  // Two equal entries of runs = [...] would be one point trained once.
  std::set<std::string> entries;
  for (size_t i = 0; i < explicit_points.size(); ++i) {
    std::map<std::string, std::string> fields;
    for (const auto& g : explicit_points[i]) fields[g.field] = point_text(g);
    std::string text;
    for (const auto& [f, v] : fields) text += (text.empty() ? "" : ", ") + f + " = " + v;
    if (!entries.insert(text).second)
      throw InputError("sweep.runs[" + std::to_string(i) + "]: {" + text + "} is given twice");
  }

  // The grid's size, before anything is expanded.
  std::size_t total = have_runs ? explicit_points.size() : 1;
  for (const auto& [axis, values] : axes) {
    if (total > kMaxSweepRuns / values.size()) throw InputError("sweep." + axis + ": the grid has more than " + std::to_string(kMaxSweepRuns) + " runs");
    total *= values.size();
  }
  if (total > kMaxSweepRuns / static_cast<std::size_t>(grid.seeds))
    throw InputError("sweep.seeds: the grid has more than " + std::to_string(kMaxSweepRuns) + " runs");
  if (explicit_points.empty()) explicit_points.emplace_back();

  // Where a field's shared value comes from, for messages about a field no point sets.
  auto shared_where = [&](const std::string& field) {
    for (const auto& s : scalars)
      if (s.field == field) return s.where;
    const std::string table = is_crawler_field(field) ? "crawler." : "training.";
    return table + field;
  };

  std::set<std::string> seen, extra_columns, varied_anywhere;
  int point_index = 0;
  for (const auto& entry : explicit_points) {
    std::vector<size_t> odometer(axes.size(), 0);
    for (bool more = true; more;) {
      std::vector<Given> given = scalars;  // later entries override earlier ones
      std::set<std::string> keyed;         // the fields this point sets itself
      for (const auto& g : entry) {
        given.push_back(g);
        keyed.insert(g.field);
      }
      for (size_t a = 0; a < axes.size(); ++a) {
        given.push_back({axes[a].first, "sweep." + axes[a].first, axes[a].second[odometer[a]]});
        keyed.insert(axes[a].first);
      }
      TrainParams p = base;
      bool arch_given = shared.count("training.arch") > 0, centers_given = shared.count("training.centers") > 0;
      std::map<std::string, std::string> where_of;
      for (const auto& g : given) {
        set_grid_field(p, g);
        where_of[g.field] = g.where;
        arch_given = arch_given || g.field == "arch";
        centers_given = centers_given || g.field == "centers";
      }
      // N = Ns is the default crawler (0): one point, named and seeded as the crawler without a wavelength.
      if (p.crawler.wavelength == p.crawler.suckers) p.crawler.wavelength = 0;
      auto where = [&](const std::string& field) { return where_of.count(field) ? where_of[field] : shared_where(field); };
      std::string values_text;  // for messages: the point's own values
      for (const auto& g : given)
        if (keyed.count(g.field)) values_text += (values_text.empty() ? "" : ", ") + g.field + " = " + point_text(g);
      const std::string at = values_text.empty() ? "" : " (at " + values_text + ")";
      if (!arch_given) throw InputError("sweep.arch: missing (the architectures to train, e.g. arch = [\"hive\", \"cc\"])");
      const bool chosen_k = takes_centers(p.arch);
      if (chosen_k && !centers_given)
        throw InputError("sweep.centers: required for " + std::string(arch_name(p.arch)) + " (K control centres, dividing suckers)" + at);
      // Centres mean nothing to sucker agents and central has one: those points ignore them,
      // so arch = ["hive", "cc"] x centers = [2, 3] gives one hive point, not two.
      if (!chosen_k) keyed.erase("centers");
      keyed.insert("arch");
      keyed.insert("suckers");
      if (chosen_k) keyed.insert("centers");

      const TrainParams resolved = resolve(p);
      std::string error;
      if (const FieldError err = validate(resolved); !err.empty()) {
        const bool table_too_big = err.field == "max_table_gb" && check_fields(resolved, train_fields()).empty();
        if (!table_too_big) throw InputError(where(err.field) + ": " + err.message + at);
        error = err.message;  // a run that fails, recorded in the summary; the others go on
      }
      // The statistics take the best of exploration_episodes + 1 policies: a larger count given
      // on purpose would silently shrink to that.
      if ((where_of.count("best_count") || shared.count("training.best_count")) &&
          resolved.best_count > resolved.exploration_episodes + 1)
        throw InputError(where("best_count") + ": " + std::to_string(resolved.best_count) + " is more than the " +
                         std::to_string(resolved.exploration_episodes + 1) +
                         " policies a run stores (exploration_episodes + 1)" + at);
      std::string key;
      for (const auto& f : keyed) key += f + "=" + sweep_value_text(p, f) + "\n";
      if (seen.insert(key).second) {
        const std::vector<std::string> varied(keyed.begin(), keyed.end());
        std::vector<std::string> seeded;
        for (const auto& f : varied)
          if (!common.count(f)) seeded.push_back(f);
        varied_anywhere.insert(keyed.begin(), keyed.end());
        for (const auto& f : keyed)
          if (f != "arch" && f != "suckers" && f != "centers") extra_columns.insert(f);
        for (int s = 0; s < grid.seeds; ++s) {
          SweepRun r;
          r.point = point_index;
          r.seed_index = s;
          r.varied = varied;
          r.params = resolved;
          r.params.seed = run_seed(grid.base_seed, resolved, seeded, s);
          r.name = run_name(r.params, varied);
          r.error = error;
          r.cost = error.empty() ? run_cost(r.params) : 0.0;
          grid.runs.push_back(std::move(r));
        }
        ++point_index;
      }
      // Next combination: the last axis turns fastest.
      more = false;
      for (size_t a = axes.size(); a-- > 0;) {
        if (++odometer[a] < axes[a].second.size()) {
          more = true;
          break;
        }
        odometer[a] = 0;
      }
    }
  }
  // Only the fields a point varies enter its seed: leaving out another would mean nothing.
  for (const auto& f : common)
    if (!varied_anywhere.count(f))
      throw InputError("sweep.common_seeds: " + f + " is not varied by the grid (only the fields its points set enter a seed)");
  grid.common_seeds.assign(common.begin(), common.end());
  grid.columns = {"arch", "suckers", "centers"};
  grid.columns.insert(grid.columns.end(), extra_columns.begin(), extra_columns.end());
  return grid;
}

SweepGrid read_sweep_grid(const std::filesystem::path& path, const std::string& option) {
  const std::string text = read_input_file(path, option);
  return parse_sweep_grid(text, path.string());
}

std::string former_scheme_run(const std::filesystem::path& dir, const SweepGrid& g) {
  namespace fs = std::filesystem;
  const fs::path runs = dir / "runs";
  std::error_code ec;
  if (!fs::is_directory(runs, ec)) return "";
  for (const auto& r : g.runs) {
    // The former name: the point's fields by name (wavelength among them), then -sI.
    std::string name(arch_name(r.params.arch));
    name.append("-ns").append(std::to_string(r.params.crawler.suckers));
    if (takes_centers(r.params.arch)) name.append("-k").append(std::to_string(r.params.centers));
    for (const auto& f : r.varied)
      if (f != "arch" && f != "suckers" && f != "centers") name.append("-").append(f).append(sweep_value_text(r.params, f));
    name.append("-s").append(std::to_string(r.seed_index));
    const fs::path old = runs / name;
    if (!fs::is_regular_file(old / "config.toml", ec)) continue;
    std::string diff = config_difference(old / "config.toml", r.params);
    if (diff.empty()) diff = "the same configuration";
    return old.string() + " holds seed " + std::to_string(r.seed_index) + " of its point named by the sweep's former scheme (now " +
           (runs / r.name).string() + "): " + diff;
  }
  // A run of the former scheme whose point this grid no longer has.
  static const std::regex former(".*-s[0-9]+");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(runs, ec))
    if (std::regex_match(e.path().filename().string(), former) && fs::is_regular_file(e.path() / "config.toml", ec))
      names.push_back(e.path().filename().string());
  if (names.empty()) return "";
  std::sort(names.begin(), names.end());
  return (runs / names.front()).string() + " holds a run named by the sweep's former scheme (-sI; runs are now named -seedS)";
}

std::vector<int> longest_first(const SweepGrid& g, const std::vector<int>& runs) {
  std::vector<int> order = runs;
  std::stable_sort(order.begin(), order.end(), [&g](int a, int b) {
    return g.runs[static_cast<size_t>(a)].cost > g.runs[static_cast<size_t>(b)].cost;
  });
  return order;
}

std::vector<int> shard_runs(const SweepGrid& g, int shard, int shards) {
  std::vector<int> all(g.runs.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<double> load(static_cast<size_t>(shards), 0.0);
  std::vector<int> mine;
  for (int r : longest_first(g, all)) {
    // Longest processing time first: each run to the shard with the least work so far.
    const size_t to = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    // Runs that cost nothing (they fail at once) still spread evenly.
    load[to] += g.runs[static_cast<size_t>(r)].cost + 1e-9;
    if (static_cast<int>(to) == shard) mine.push_back(r);
  }
  return mine;
}

}  // namespace crawlerlab
