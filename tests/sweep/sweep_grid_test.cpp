// Sweep grids: a grid expands to the cartesian product of its lists (crossed with explicit
// points), each run is seeded and named by the one scheme of store/run_naming.h (its seed
// depends on its own point and seed index only, as reproduce's runs; common_seeds leaves fields
// out of it), a folder of the former
// scheme is recognised, bad grids fail naming the field, and shards split the runs without
// overlap, balanced by expected cost.
#include "store/sweep_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <unistd.h>

#include "engine/random.h"
#include "io/atomic_file.h"
#include "io/errors.h"
#include "store/config_toml.h"

namespace crawlerlab {
namespace {

SweepGrid parse(const std::string& text) { return parse_sweep_grid(text, "grid.toml"); }

std::vector<std::string> names(const SweepGrid& g) {
  std::vector<std::string> n;
  for (const auto& r : g.runs) n.push_back(r.name);
  return n;
}

// The rule of store/run_naming.h, restated: derive_seed of the base and the point's key (decimal
// digits of N, the architecture's number, Ns and K, K = 1 for sucker agents), each other varied
// field "FIELD=VALUE" (by name) folded in by its FNV-1a hash, then the seed index when it is > 0.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001B3ull;
  return h;
}
std::uint64_t rule_seed(std::uint64_t base, ArchKind arch, int ns, int k, int index,
                        const std::vector<std::string>& others = {}, int wavelength = 0) {
  std::uint64_t s = derive_seed(base, static_cast<std::uint64_t>(wavelength) * 1000000000u +
                                          static_cast<std::uint64_t>(arch) * 1000000u + static_cast<std::uint64_t>(ns) * 1000u +
                                          static_cast<std::uint64_t>(k));
  for (const auto& f : others) s = derive_seed(s, fnv1a(f));
  return index > 0 ? derive_seed(s, static_cast<std::uint64_t>(index)) : s;
}
// The rule's name: the point's stem, then -seedS.
std::string rule_name(const std::string& stem, std::uint64_t seed) { return stem + "-seed" + std::to_string(seed); }

// The message of the InputError that parsing `text` throws ("" when it does not throw).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepGrid, ListsMakeTheCartesianProductPointMajorSeedMinor) {
  const SweepGrid g = parse("[sweep]\narch = [\"hive\", \"distributed\"]\nsuckers = [4, 5]\nseeds = 2\n");
  // Lists keep their order; the first field (by name) turns slowest.
  std::vector<std::string> expected;
  for (ArchKind a : {ArchKind::hive, ArchKind::distributed})
    for (int ns : {4, 5})
      for (int i : {0, 1})
        expected.push_back(rule_name(std::string(arch_name(a)) + "-ns" + std::to_string(ns), rule_seed(1, a, ns, 1, i)));
  EXPECT_EQ(names(g), expected);
  EXPECT_EQ(g.runs[6].params.crawler.suckers, 5);
  EXPECT_EQ(g.runs[6].params.arch, ArchKind::distributed);
  EXPECT_EQ(g.runs[6].params.steps_per_episode, 54000);  // resolved: the architecture's default
  std::set<std::uint64_t> seeds;
  for (const auto& r : g.runs) seeds.insert(r.params.seed);
  EXPECT_EQ(seeds.size(), g.runs.size());
}

TEST(SweepGrid, SharedTablesApplyToEveryRunAndVariedFieldsNameTheRuns) {
  const SweepGrid g = parse(
      "[sweep]\narch = \"cc\"\ncenters = 2\nsuckers = 6\nexploration_alpha = [0.001, 0.01]\nmass = [0, 0.5]\n"
      "[training]\nmax_episodes = 30\n[crawler]\ndt = 0.05\n");
  ASSERT_EQ(g.runs.size(), 4u);
  EXPECT_EQ(g.runs[0].name, rule_name("cc-ns6-k2-exploration_alpha0.001-mass0",
                                      rule_seed(1, ArchKind::cc, 6, 2, 0, {"exploration_alpha=0.001", "mass=0"})));
  EXPECT_EQ(g.runs[3].name, rule_name("cc-ns6-k2-exploration_alpha0.01-mass0.5",
                                      rule_seed(1, ArchKind::cc, 6, 2, 0, {"exploration_alpha=0.01", "mass=0.5"})));
  for (const auto& r : g.runs) {
    EXPECT_EQ(r.params.max_episodes, 30);
    EXPECT_EQ(r.params.crawler.dt, 0.05);
    EXPECT_EQ(r.params.centers, 2);
  }
  EXPECT_EQ(g.columns, (std::vector<std::string>{"arch", "suckers", "centers", "exploration_alpha", "mass"}));
}

TEST(SweepGrid, AddingAPointOrASeedChangesNoOtherRunsSeed) {
  const SweepGrid small = parse("[sweep]\narch = [\"hive\", \"cc\"]\ncenters = 2\nsuckers = [4, 6]\nseeds = 2\n");
  const SweepGrid grown = parse("[sweep]\narch = [\"cc\", \"hive\", \"central\"]\ncenters = 2\nsuckers = [8, 6, 4]\nseeds = 3\n");
  std::map<std::string, std::uint64_t> seed_of;
  for (const auto& r : grown.runs) seed_of[r.name] = r.params.seed;
  for (const auto& r : small.runs) {
    ASSERT_TRUE(seed_of.count(r.name)) << r.name;
    EXPECT_EQ(seed_of[r.name], r.params.seed) << r.name;
  }
  EXPECT_EQ(grown.runs.size(), 27u);
}

TEST(SweepGrid, CommonSeedsPairThePointsThatDifferOnlyInThoseFields) {
  const SweepGrid g = parse("[sweep]\narch = \"hive\"\nsuckers = [4, 6]\nexploration_alpha = [0.01, 0.002]\n"
                            "mass = [0, 0.5]\nseeds = 2\ncommon_seeds = [\"exploration_alpha\"]\n");
  ASSERT_EQ(g.runs.size(), 16u);
  EXPECT_EQ(g.common_seeds, std::vector<std::string>{"exploration_alpha"});
  std::set<std::string> all_names;
  for (const auto& r : g.runs) {
    all_names.insert(r.name);
    // The seed leaves exploration_alpha out but keeps mass, the other varied field.
    EXPECT_EQ(r.params.seed, run_seed(1, r.params, {"mass"}, r.seed_index)) << r.name;
    EXPECT_EQ(r.params.seed, rule_seed(1, ArchKind::hive, r.params.crawler.suckers, 1, r.seed_index,
                                       {"mass=" + sweep_value_text(r.params, "mass")})) << r.name;
    EXPECT_NE(r.name.find("exploration_alpha"), std::string::npos) << r.name;
  }
  EXPECT_EQ(all_names.size(), g.runs.size());  // names still tell the runs apart
  // Without common_seeds, the same grid seeds every run of its own.
  const SweepGrid apart = parse("[sweep]\narch = \"hive\"\nsuckers = [4, 6]\nexploration_alpha = [0.01, 0.002]\n"
                                "mass = [0, 0.5]\nseeds = 2\n");
  std::set<std::uint64_t> paired, distinct;
  for (const auto& r : g.runs) paired.insert(r.params.seed);
  for (const auto& r : apart.runs) distinct.insert(r.params.seed);
  EXPECT_EQ(paired.size(), 8u);
  EXPECT_EQ(distinct.size(), 16u);
}

TEST(SweepGrid, CentresApplyOnlyWhereThereAreCentres) {
  const SweepGrid g = parse("[sweep]\narch = [\"hive\", \"cc\", \"central\"]\ncenters = [2, 3]\nsuckers = 6\n");
  EXPECT_EQ(names(g), (std::vector<std::string>{rule_name("hive-ns6", rule_seed(1, ArchKind::hive, 6, 1, 0)),
                                                rule_name("cc-ns6-k2", rule_seed(1, ArchKind::cc, 6, 2, 0)),
                                                rule_name("cc-ns6-k3", rule_seed(1, ArchKind::cc, 6, 3, 0)),
                                                rule_name("central-ns6", rule_seed(1, ArchKind::central, 6, 1, 0))}));
  EXPECT_EQ(g.runs[3].params.centers, 1);
  EXPECT_EQ(g.runs[0].params.centers, 0);
}

TEST(SweepGrid, ExplicitPointsAreCrossedWithTheLists) {
  const SweepGrid g = parse(
      "[sweep]\nruns = [{arch = \"hive\", suckers = 12}, {arch = \"cc\", centers = 2, suckers = 8}]\nmass = [0, 1]\n");
  EXPECT_EQ(names(g), (std::vector<std::string>{rule_name("hive-ns12-mass0", rule_seed(1, ArchKind::hive, 12, 1, 0, {"mass=0"})),
                                                rule_name("hive-ns12-mass1", rule_seed(1, ArchKind::hive, 12, 1, 0, {"mass=1"})),
                                                rule_name("cc-ns8-k2-mass0", rule_seed(1, ArchKind::cc, 8, 2, 0, {"mass=0"})),
                                                rule_name("cc-ns8-k2-mass1", rule_seed(1, ArchKind::cc, 8, 2, 0, {"mass=1"}))}));
}

TEST(SweepGrid, TheWavelengthNamesAndSeedsAsInReproduceAndNEqualNsIsTheDefaultCrawler) {
  const SweepGrid g = parse("[sweep]\narch = \"hive\"\nsuckers = 6\nwavelength = [0, 3, 6]\nbase_seed = 7\nseeds = 2\n");
  // wavelength = 6 at Ns = 6 is the crawler of wavelength = 0: one point, not two.
  EXPECT_EQ(names(g), (std::vector<std::string>{rule_name("hive-ns6", rule_seed(7, ArchKind::hive, 6, 1, 0)),
                                                rule_name("hive-ns6", rule_seed(7, ArchKind::hive, 6, 1, 1)),
                                                rule_name("hive-ns6-wavelength3", rule_seed(7, ArchKind::hive, 6, 1, 0, {}, 3)),
                                                rule_name("hive-ns6-wavelength3", rule_seed(7, ArchKind::hive, 6, 1, 1, {}, 3))}));
  EXPECT_EQ(g.runs[0].params.crawler.wavelength, 0);
  EXPECT_EQ(g.runs[2].params.crawler.wavelength, 3);
  EXPECT_EQ(g.columns, (std::vector<std::string>{"arch", "suckers", "centers", "wavelength"}));
}

TEST(SweepGrid, SeedsAreThoseOfTrainsAndReproducesOneScheme) {
  const SweepGrid g = parse("[sweep]\narch = [\"hive\", \"cc\"]\ncenters = 2\nsuckers = 12\nmass = 0.5\nseeds = 3\nbase_seed = 5\n");
  for (const auto& r : g.runs) {
    EXPECT_EQ(r.params.seed, run_seed(5, r.params, r.varied, r.seed_index)) << r.name;
    EXPECT_EQ(r.name, run_name(r.params, r.varied));
  }
}

TEST(SweepGrid, ARunOfTheFormerSchemeIsFoundWithItsFirstDifference) {
  namespace fs = std::filesystem;
  const SweepGrid g = parse("[sweep]\narch = \"hive\"\nsuckers = [4, 5]\nmass = [0.5]\nseeds = 2\n");
  const fs::path dir = fs::temp_directory_path() / ("crawlerlab_former_scheme_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "runs" / g.runs[0].name);
  EXPECT_EQ(former_scheme_run(dir, g), "") << "runs of the present scheme are no former run";
  // Seed 1 of hive Ns = 5 as the former scheme named it, with the seed it gave (a hash: any other).
  TrainParams old = g.runs[3].params;
  old.seed = 12345;
  write_file_atomic(dir / "runs" / "hive-ns5-mass0.5-s1" / "config.toml", toml_text(train_config_document(old)));
  const std::string m = former_scheme_run(dir, g);
  EXPECT_EQ(m.rfind((dir / "runs" / "hive-ns5-mass0.5-s1").string() + " holds seed 1", 0), 0u) << m;
  EXPECT_NE(m.find("training.seed is 12345 there, " + std::to_string(g.runs[3].params.seed) + " here"), std::string::npos) << m;
  // A former run of a point the grid no longer has is found too.
  fs::remove_all(dir / "runs" / "hive-ns5-mass0.5-s1");
  write_file_atomic(dir / "runs" / "hive-ns9-s0" / "config.toml", toml_text(train_config_document(old)));
  EXPECT_NE(former_scheme_run(dir, g).find("hive-ns9-s0 holds a run named by the sweep's former scheme"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SweepGrid, BadGridsNameTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {"[sweep]\narch = \"hive\"\nsucker = [4]\n", "sweep.sucker: unknown field"},
      {"[sweep]\narch = \"hive\"\n[training]\nmax_episodes = [10, 20]\n", "training.max_episodes: a list where a scalar"},
      {"[sweep]\narch = \"hive\"\n[crawler]\nmass = [0, 1]\n", "crawler.mass: a list where a scalar"},
      {"[sweep]\narch = \"cc\"\ncenters = [2, 4]\nsuckers = 6\n", "sweep.centers"},
      {"[sweep]\narch = \"hive\"\nsuckers = []\n", "sweep.suckers: an empty list"},
      {"[sweep]\nruns = []\n", "sweep.runs: an empty list"},
      {"[sweep]\narch = \"hive\"\nseeds = 0\n", "sweep.seeds: must be"},
      {"[sweep]\narch = \"hive\"\nseeds = [1, 2]\n", "sweep.seeds: expected an integer"},
      {"[sweep]\nsuckers = [4, 5]\n", "sweep.arch: missing"},
      {"[sweep]\narch = \"cc\"\nsuckers = 6\n", "sweep.centers: required for cc"},
      {"[sweep]\narch = \"hive\"\nseed = 3\n", "sweep.seed: not in a sweep"},
      {"[sweep]\narch = \"hive\"\n[training]\nseed = 3\n", "training.seed: not in a sweep"},
      {"[sweep]\narch = [\"hive\", \"octopus\"]\n", "sweep.arch: expected one of"},
      {"[sweep]\narch = \"hive\"\nsuckers = [4, 1]\n", "sweep.suckers: suckers must be"},
      {"[sweep]\narch = \"hive\"\n[training]\nmax_table_gb = -1\n", "training.max_table_gb"},
      {"[sweep]\nruns = [{arch = \"hive\", suckers = [4]}]\n", "sweep.runs[0].suckers: a list where a scalar"},
      {"[sweep]\narch = \"hive\"\nsuckers = [4, 5]\nruns = [{suckers = 4}]\n", "sweep.runs[0].suckers: also a list"},
      {"[crawler]\nmass = 1\n", "grid.toml: sweep: missing"},
      {"[sweep]\narch = \"hive\"\n[extra]\nx = 1\n", "grid.toml: extra: unknown table"},
      {"[sweep]\narch = \"hive\"\nsuckers = [4, 5\n", "grid.toml:3:"},
      {"sweep = 5\n", "grid.toml: sweep: must be a table"},
      {"[sweep]\narch = [[\"hive\"]]\n", "sweep.arch: expected a list of values"},
      {"[sweep]\narch = \"hive\"\nsuckers = [4, \"five\"]\n", "sweep.suckers: expected an integer"},
      {"[sweep]\narch = \"hive\"\nsuckers = [4.5]\n", "sweep.suckers: expected an integer"},
      {"[sweep]\nruns = [1]\n", "sweep.runs[0]: expected a table"},
      {"[sweep]\narch = \"hive\"\nseeds = 1e3\n", "sweep.seeds: expected an integer"},
      {"[sweep]\narch = \"hive\"\nbase_seed = -1\n", "sweep.base_seed: expected an integer >= 0"},
      {"[sweep]\narch = \"hive\"\nmass = {a = 1}\n", "sweep.mass: expected a value or a list"},
      {"[sweep]\narch = \"hive\"\nmass = [0, 1]\ncommon_seeds = \"mass\"\n", "sweep.common_seeds: expected a list of field names"},
      {"[sweep]\narch = \"hive\"\nmass = [0, 1]\ncommon_seeds = [1]\n", "sweep.common_seeds[0]: expected a field name"},
      {"[sweep]\narch = \"hive\"\nmass = [0, 1]\ncommon_seeds = [\"masss\"]\n", "sweep.common_seeds[0]: masss: unknown field"},
      {"[sweep]\narch = \"hive\"\nsuckers = [4, 6]\ncommon_seeds = [\"suckers\"]\n", "sweep.common_seeds[0]: suckers is always part"},
      {"[sweep]\narch = \"hive\"\nmass = [0, 1]\ncommon_seeds = [\"mass\", \"mass\"]\n", "sweep.common_seeds[1]: mass is given twice"},
      {"[sweep]\narch = \"hive\"\nmass = [0, 1]\ncommon_seeds = [\"kappa\"]\n", "sweep.common_seeds: kappa is not varied"},
      {"[sweep]\narch = \"hive\"\nomega = [nan]\n", "sweep.omega: omega must be"},
      {"[sweep]\narch = \"hive\"\nsuckers = [3,4,5,6,7,8,9,10,11,12,13]\nomega = [1,2,3,4,5,6,7,8,9,10]\n"
       "mass = [1,2,3,4,5,6,7,8,9,10]\nkappa = [1,2,3,4,5,6,7,8,9,10]\nzeta0 = [1,2,3,4,5,6,7,8,9,10]\n",
       "sweep.zeta0: the grid has more than"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string e = error_of(text);
    EXPECT_EQ(e.rfind(expected, 0), 0u) << "grid:\n" << text << "\nerror: " << e << "\nexpected it to start with: " << expected;
  }
}

TEST(SweepGrid, ARunWhoseTablesExceedTheLimitIsAFailedRunNotABadGrid) {
  const SweepGrid g = parse("[sweep]\narch = [\"hive\", \"central\"]\nsuckers = 12\n[training]\nmax_table_gb = 0.00001\n");
  ASSERT_EQ(g.runs.size(), 2u);
  EXPECT_TRUE(g.runs[0].error.empty());
  EXPECT_NE(g.runs[1].error.find("max_table_gb"), std::string::npos) << g.runs[1].error;
}

TEST(SweepGrid, LongestFirstPutsCentralFirstAndShardsSplitEveryRunOnce) {
  const SweepGrid g = parse("[sweep]\narch = [\"hive\", \"cc\", \"central\", \"distributed\"]\ncenters = 2\n"
                            "suckers = [6, 8, 10]\nseeds = 3\n");
  std::vector<int> all(g.runs.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const auto order = longest_first(g, all);
  EXPECT_EQ(g.runs[static_cast<size_t>(order.front())].params.arch, ArchKind::central);
  EXPECT_EQ(g.runs[static_cast<size_t>(order.back())].params.arch, ArchKind::hive);
  for (int shards : {1, 2, 3, 7}) {
    std::multiset<int> seen;
    std::vector<double> load;
    double biggest = 0;
    for (const auto& r : g.runs) biggest = std::max(biggest, r.cost);
    for (int s = 0; s < shards; ++s) {
      double l = 0;
      for (int r : shard_runs(g, s, shards)) {
        seen.insert(r);
        l += g.runs[static_cast<size_t>(r)].cost;
      }
      load.push_back(l);
    }
    EXPECT_EQ(seen, std::multiset<int>(all.begin(), all.end())) << shards << " shards";
    // Greedy longest-first: no shard carries more than the lightest plus one run.
    EXPECT_LE(*std::max_element(load.begin(), load.end()), *std::min_element(load.begin(), load.end()) + biggest);
  }
}

// Each architecture's runs with the given attempts, at Ns = 12 and the paper's protocol.
std::map<std::string, double> costs_with_attempts(int attempts) {
  const SweepGrid g = parse("[sweep]\narch = [\"hive\", \"distributed\", \"cc\", \"central\"]\ncenters = 2\n"
                            "suckers = 12\n[training]\nmax_attempts = " + std::to_string(attempts) + "\n");
  std::map<std::string, double> c;
  for (const auto& r : g.runs) c[std::string(arch_name(r.params.arch))] = r.cost;
  return c;
}

TEST(SweepGrid, RunCostCountsTheRetriesEachArchitectureExpects) {
  const auto one = costs_with_attempts(1), five = costs_with_attempts(5);
  ASSERT_EQ(one.size(), 4u);
  // Central never retried in the ensemble: more attempts allowed cost it nothing.
  EXPECT_DOUBLE_EQ(five.at("central"), one.at("central"));
  // The hive retries most (about two attempts in three), with episodes 6000 steps longer each
  // time: about 2.9 first attempts' worth, exploration and evaluation included.
  const double hive = five.at("hive") / one.at("hive"), distributed = five.at("distributed") / one.at("distributed"),
               cc = five.at("cc") / one.at("cc");
  EXPECT_GT(hive, 2.5);
  EXPECT_LT(hive, 3.5);
  EXPECT_GT(distributed, 1.2);
  EXPECT_LT(distributed, hive);
  EXPECT_GT(cc, 1.2);
  // One attempt of each: its steps times its suckers, whatever the size of its tables.
  for (const auto& r : parse("[sweep]\narch = [\"hive\", \"central\"]\nsuckers = 12\n[training]\nmax_attempts = 1\n").runs) {
    const TrainParams& p = r.params;
    const double steps = static_cast<double>(p.max_episodes) * static_cast<double>(p.steps_per_episode) +
                         static_cast<double>(p.exploration_episodes) * static_cast<double>(p.exploration_steps) +
                         static_cast<double>(p.exploration_episodes + 1) *
                             static_cast<double>(p.eval_steps + p.crawler.equilibration_steps);
    EXPECT_DOUBLE_EQ(r.cost, steps * 12) << arch_name(p.arch);
  }
}

TEST(SweepGrid, SameTextSameGrid) {
  const std::string text = "[sweep]\narch = [\"hive\", \"cc\"]\ncenters = 2\nsuckers = [4, 6]\nseeds = 2\nbase_seed = 9\n";
  const SweepGrid a = parse(text), b = parse(text);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (size_t i = 0; i < a.runs.size(); ++i) EXPECT_EQ(a.runs[i].params.seed, b.runs[i].params.seed);
  const SweepGrid c = parse("[sweep]\narch = [\"hive\", \"cc\"]\ncenters = 2\nsuckers = [4, 6]\nseeds = 2\nbase_seed = 10\n");
  EXPECT_NE(a.runs[0].params.seed, c.runs[0].params.seed);  // base_seed changes every seed
}

}  // namespace
}  // namespace crawlerlab
