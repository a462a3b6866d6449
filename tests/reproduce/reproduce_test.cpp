// `crawlerlab reproduce fig3|fig6|appendix --quick` end to end: the files each figure documents exist and
// parse, its plots are not blank, the properties of the paper that a quick run can show hold,
// and --jobs 1 and --jobs 2 write identical data.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/npy.h"
#include "render/png_sink.h"
#include "run_cli.h"
#include "ui/reproduce/points.h"

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

using Table = std::vector<std::map<std::string, std::string>>;

// Parses a CSV with a header; fails the test when a row has the wrong number of fields.
Table read_csv(const fs::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::string cell;
    std::istringstream ss(l);
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    return f;
  };
  std::getline(in, line);
  header = split(line);
  Table t;
  while (std::getline(in, line)) {
    const auto f = split(line);
    EXPECT_EQ(f.size(), header.size()) << path << ": " << line;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < f.size() && i < header.size(); ++i) row[header[i]] = f[i];
    t.push_back(row);
  }
  return t;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) { return std::stod(row.at(key)); }

// Every documented file exists; every plot has axes, text and data.
void check_files_and_plots(const fs::path& root, const std::string& fig6_err) {
  for (const char* f : {"fig3/fig3.csv", "fig3/references.csv", "fig3/report.md", "fig3/fig3a_distributed.png",
                        "fig3/fig3b_centralized.png", "fig6/fig6.csv", "fig6/report.md", "fig6/fig6b_spring_words.png",
                        "fig6/fig6c_band_velocity.png", "fig6/fig6a_kymograph_central.png",
                        "fig6/fig6a_kymograph_random_deterministic.png", "fig6/fig6a_spring_bits_hive.npy"})
    EXPECT_TRUE(fs::is_regular_file(root / "j1" / f)) << f;
  for (const auto& e : fs::recursive_directory_iterator(root / "j1")) {
    if (e.path().extension() != ".png" || e.path().string().find("/runs/") != std::string::npos) continue;
    const render::Image img = render::read_png(e.path());
    ASSERT_GT(img.width, 100) << e.path();
    // Not blank: a plot has axes, text and data, so many pixels differ from the background.
    std::set<std::uint32_t> colours;
    long long non_background = 0;
    const std::uint8_t* bg = img.rgba.data();
    for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
      colours.insert(static_cast<std::uint32_t>(img.rgba[i] << 16 | img.rgba[i + 1] << 8 | img.rgba[i + 2]));
      non_background += img.rgba[i] != bg[0] || img.rgba[i + 1] != bg[1] || img.rgba[i + 2] != bg[2];
    }
    EXPECT_GT(colours.size(), 20u) << e.path();
    EXPECT_GT(non_background, static_cast<long long>(img.width) * img.height / 50) << e.path();
  }
  const std::string report = read_file((root / "j1" / "fig3") / "report.md");
  EXPECT_NE(report.find("| Ns of the fastest hive |"), std::string::npos);
  EXPECT_NE(fig6_err.find("reused"), std::string::npos) << "fig6 should read back fig3's runs: " << fig6_err;
}

// The paper: pulse and hive speeds peak near Ns = 12, between the smallest and largest Ns.
void check_peaks(const fs::path& root) {
  const Table refs = read_csv((root / "j1" / "fig3") / "references.csv");
  ASSERT_GE(refs.size(), 3u);
  std::vector<double> pulse, hive;
  for (const auto& r : refs) pulse.push_back(num(r, "pulse"));
  std::map<int, double> hive_by_ns;
  for (const auto& r : read_csv((root / "j1" / "fig3") / "fig3.csv"))
    if (r.at("arch") == "hive") hive_by_ns[std::stoi(r.at("suckers"))] = num(r, "best_mean");
  for (const auto& [n, v] : hive_by_ns) hive.push_back(v);
  ASSERT_EQ(hive.size(), refs.size());
  for (const auto* y : {&pulse, &hive}) {
    const auto peak = std::max_element(y->begin(), y->end()) - y->begin();
    EXPECT_GT(peak, 0);
    EXPECT_LT(peak, static_cast<long>(y->size()) - 1);
  }
}

// The paper: centralised control (cc with 2 centres) beats the hive at Ns = 12.
void check_cc2_beats_hive(const fs::path& root) {
  double hive = NAN, cc2 = NAN;
  for (const auto& r : read_csv((root / "j1" / "fig3") / "fig3.csv")) {
    if (r.at("suckers") != "12") continue;
    if (r.at("arch") == "hive") hive = num(r, "best_mean");
    if (r.at("arch") == "cc" && r.at("centers") == "2") cc2 = num(r, "best_mean");
  }
  EXPECT_NEAR(hive, 0.0157906744, 1e-9);  // the hive learns pi_H
  EXPECT_GT(cc2, hive);
}

// The paper: the best central policy visits few spring words, a random deterministic one more.
void check_spring_words(const fs::path& root) {
  std::map<std::string, double> words;
  for (const auto& r : read_csv((root / "j1" / "fig6") / "fig6.csv")) words[r.at("policy")] = num(r, "distinct_spring_words");
  ASSERT_TRUE(words.count("central") && words.count("random deterministic"));
  EXPECT_GT(words["random deterministic"], words["central"]);
  EXPECT_LE(words["random deterministic"], 2048);
}

// Appendix C: each learner has a row per N, from a run trained at that N.
void check_learned_periodicity(const fs::path& root, const std::string& err) {
  std::map<std::string, std::set<int>> rows;
  for (const auto& r : read_csv((root / "j1" / "appendix") / "periodicity_importance.csv")) {
    rows[r.at("policy")].insert(std::stoi(r.at("N")));
    const int most = std::stoi(r.at("most_important"));
    EXPECT_TRUE(most >= 0 && most < 12) << r.at("policy");
  }
  for (const char* name : {"reference-hive", "pulse", "hive (learned)", "cc K=2 (learned)"})
    EXPECT_EQ(rows[name], (std::set<int>{6, 12, 24})) << name;
  int trained_at_n = 0;
  for (const auto& e : fs::directory_iterator(root / "j1" / "runs"))
    if (e.path().filename().string().find("-wavelength") != std::string::npos) {
      ++trained_at_n;
      EXPECT_TRUE(fs::is_regular_file(e.path() / "best_policy.json")) << e.path();
    }
  EXPECT_EQ(trained_at_n, 4);  // 2 learners x N = 6, 24
  EXPECT_NE(err.find("reused"), std::string::npos) << "N = Ns = 12 should reuse fig3's runs: " << err;
}

// Data files and the runs behind them are identical for --jobs 1 and --jobs 2.
void check_jobs_independence(const fs::path& root) {
  for (const char* f : {"fig3.csv", "references.csv"})
    EXPECT_EQ(read_file((root / "j1" / "fig3") / f), read_file((root / "j2" / "fig3") / f)) << f;
  // Every run's stored policies, too (the folders hold the same runs).
  for (const auto& e : fs::directory_iterator(root / "j2" / "runs"))
    for (const char* f : {"policies.csv", "policies.npy", "learning_curve.csv"})
      EXPECT_EQ(read_file(e.path() / f), read_file(root / "j1" / "runs" / e.path().filename() / f)) << e.path() << f;
}

TEST(ReproduceQuick, Fig3AndFig6ShowThePapersPropertiesForAnyJobs) {
  // CTest runs each TEST in its own process, so one TEST makes the runs (about a minute on 2
  // cores) and the checks are functions over them.
  const fs::path root = testing::fresh_temp_dir("reproduce_quick");
  for (int jobs : {1, 2}) {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on chains of string temporaries.
    std::string args = "reproduce fig3 --quick --jobs ";
    std::string folder = "j";
    folder.append(std::to_string(jobs));
    args.append(std::to_string(jobs)).append(" --out ").append((root / folder).string());
    const auto r = run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // fig6 reads the Ns = 12 runs that fig3 trained: it must reuse them.
  const auto fig6 = run_cli("reproduce fig6 --quick --jobs 2 --out " + (root / "j1").string());
  ASSERT_EQ(fig6.exit_code, 0) << fig6.err;
  // The appendix trains hive and cc K=2 at N = 6 and 24 and reuses fig3's N = Ns = 12 runs.
  const auto appendix = run_cli("reproduce appendix --quick --jobs 2 --out " + (root / "j1").string());
  ASSERT_EQ(appendix.exit_code, 0) << appendix.err;
  check_learned_periodicity(root, appendix.err);
  check_files_and_plots(root, fig6.err);
  check_peaks(root);
  check_cc2_beats_hive(root);
  check_spring_words(root);
  check_jobs_independence(root);
  std::error_code ec;
  fs::remove_all(root, ec);
}

// A point whose Q tables outgrow --max-table-gb is not trained: Fig. 3 is made without it, and
// its report says which and why. 10 KB holds central at Ns = 5 (16 rows of 320 bytes) but
// not at 8 (during training) or 12 (up front).
TEST(ReproduceQuick, Fig3SkipsPointsWhoseTablesOutgrowTheMemoryAndSaysSo) {
  const fs::path root = testing::fresh_temp_dir("reproduce_memory");
  const fs::path out = root / "m";
  const auto r = run_cli("reproduce fig3 --quick --jobs 2 --max-table-gb 0.00001 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("not trained"), std::string::npos) << r.err;
  const std::string report = read_file(out / "fig3" / "report.md");
  for (const char* line : {"**Not trained:** central at Ns = 8", "**Not trained:** central at Ns = 12"})
    EXPECT_NE(report.find(line), std::string::npos) << line << "\n" << report;
  std::set<std::string> central;
  int rows = 0;
  for (const auto& row : read_csv(out / "fig3" / "fig3.csv")) {
    ++rows;
    if (row.at("arch") == "central") central.insert(row.at("suckers"));
  }
  EXPECT_EQ(central, (std::set<std::string>{"5"}));
  size_t skipped = 0;
  for (size_t at = report.find("**Not trained:**"); at != std::string::npos; at = report.find("**Not trained:**", at + 1)) ++skipped;
  size_t runs = 0;  // the training stage's status files: one per run of the plan
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out / "status")) ++runs;
  EXPECT_GT(skipped, 2u);
  EXPECT_EQ(rows + skipped, runs) << "every point is either in fig3.csv or named as not trained";
  EXPECT_TRUE(fs::exists(out / "fig3" / "fig3b_centralized.png"));
  std::error_code ec;
  fs::remove_all(root, ec);
}

// --seeds 3: three runs per Fig. 3 point, every one in fig3.csv, their spread in
// fig3_ensemble.csv, the report over seeds; seed index 0 is the run of a single-seed reproduce,
// which then reads it back without training.
TEST(ReproduceQuick, Fig3OverThreeSeeds) {
  const fs::path root = testing::fresh_temp_dir("reproduce_seeds");
  const fs::path out = root / "s3";
  auto r = run_cli("reproduce fig3 --quick --seeds 3 --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Table rows = read_csv(out / "fig3" / "fig3.csv");
  std::map<std::string, std::set<std::string>> seeds_of;  // point -> seed indices
  std::map<std::string, std::set<std::string>> seed_values;
  std::map<std::string, std::string> seed0_mean;
  for (const auto& row : rows) {
    const std::string point = row.at("arch") + "/" + row.at("centers") + "/" + row.at("suckers");
    seeds_of[point].insert(row.at("seed_index"));
    seed_values[point].insert(row.at("seed"));
    if (row.at("seed_index") == "0") seed0_mean[point] = row.at("best_mean");
  }
  ASSERT_FALSE(seeds_of.empty());
  for (const auto& [point, idx] : seeds_of) {
    EXPECT_EQ(idx, (std::set<std::string>{"0", "1", "2"})) << point;
    EXPECT_EQ(seed_values[point].size(), 3u) << point << ": three different seeds";
  }
  const Table ens = read_csv(out / "fig3" / "fig3_ensemble.csv");
  EXPECT_EQ(ens.size(), seeds_of.size());
  for (const auto& e : ens) {
    EXPECT_EQ(e.at("seeds"), "3");
    const double q1 = std::stod(e.at("best_mean_q1")), med = std::stod(e.at("best_mean_median")),
                 q3 = std::stod(e.at("best_mean_q3")), mean = std::stod(e.at("best_mean_mean"));
    EXPECT_LE(q1, med);
    EXPECT_LE(med, q3);
    EXPECT_LE(std::stod(e.at("best_mean_ci_low")), mean);
    EXPECT_GE(std::stod(e.at("best_mean_ci_high")), mean);
    const double f = std::stod(e.at("converged_fraction"));
    EXPECT_TRUE(f == 0 || std::abs(f - 1.0 / 3) < 1e-9 || std::abs(f - 2.0 / 3) < 1e-9 || f == 1) << f;
  }
  const std::string report = read_file(out / "fig3" / "report.md");
  EXPECT_NE(report.find("over 3 seeds"), std::string::npos);
  EXPECT_NE(report.find(" of 3 |"), std::string::npos) << "the paired comparisons";
  for (const char* png : {"fig3a_distributed.png", "fig3b_centralized.png"}) EXPECT_TRUE(fs::exists(out / "fig3" / png));

  int folders = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out / "runs")) ++folders;
  EXPECT_EQ(folders, static_cast<int>(rows.size()));

  // Every seed's row keeps what training learned (its run's summary), and that speed is what
  // simulate measures of the run's training_policy.json (checked on one run per architecture).
  std::map<std::string, fs::path> run_of;  // "arch/centers/suckers/seed" -> run folder
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    const auto sum = nlohmann::json::parse(read_file(e.path() / "summary.json"));
    run_of[sum.at("arch").get<std::string>() + "/" + std::to_string(sum.at("centers").get<int>()) + "/" +
           std::to_string(sum.at("suckers").get<int>()) + "/" + std::to_string(sum.at("seed").get<std::uint64_t>())] = e.path();
  }
  std::set<std::string> simulated;
  for (const auto& row : rows) {
    const std::string key = row.at("arch") + "/" + row.at("centers") + "/" + row.at("suckers") + "/" + row.at("seed");
    ASSERT_TRUE(run_of.count(key)) << key;
    const auto sum = nlohmann::json::parse(read_file(run_of[key] / "summary.json"));
    ASSERT_FALSE(row.at("training_policy_velocity").empty()) << key;
    EXPECT_EQ(std::stod(row.at("training_policy_velocity")), sum.at("training_policy_velocity").get<double>()) << key;
    // fig3.csv writes -1 where the summary has null (no collapse), as for converged_episode.
    const std::string collapse = sum.at("collapse_episode").is_null() ? "-1" : std::to_string(sum.at("collapse_episode").get<int>());
    EXPECT_EQ(row.at("collapse_episode"), collapse) << key;
    if (!simulated.insert(row.at("arch")).second) continue;
    const auto sim = run_cli("simulate --steps 20000 --json --suckers " + row.at("suckers") + " --policy " +
                             (run_of[key] / "training_policy.json").string());
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    EXPECT_EQ(nlohmann::json::parse(sim.out).at("velocity").get<double>(), sum.at("training_policy_velocity").get<double>()) << key;
  }
  EXPECT_EQ(simulated.size(), 5u) << "hive, distributed, cc, cc-hive and central";

  // Figs. 4 and 5 over the same seeds read Fig. 3's Ns = 12 runs: every seed's value, strip
  // plots, the claims as k of 3; nothing new is trained.
  for (const char* fig : {"fig4", "fig5"}) {
    r = run_cli(std::string("reproduce ") + fig + " --quick --seeds 3 --jobs 2 --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << fig << ": " << r.err;
    std::map<std::string, std::set<std::string>> seeds_of_arch;
    for (const auto& row : read_csv(out / fig / (std::string(fig) + "_seeds.csv")))
      seeds_of_arch[row.at("arch")].insert(row.at("seed_index"));
    EXPECT_EQ(seeds_of_arch.size(), 5u) << fig << ": the five Ns = 12 architectures";
    for (const auto& [arch, idx] : seeds_of_arch) EXPECT_EQ(idx, (std::set<std::string>{"0", "1", "2"})) << fig << " " << arch;
    const std::string rep = read_file(out / fig / "report.md");
    EXPECT_NE(rep.find("### Over seeds"), std::string::npos) << fig;
    EXPECT_NE(rep.find(" of 3 |"), std::string::npos) << fig << ": the claims over seeds";
  }
  for (const char* png : {"fig4/fig4b_one_failure_seeds.png", "fig4/fig4d_head_drop_seeds.png", "fig5/fig5a_distinct_seeds.png",
                          "fig5/fig5a_most_frequent_seeds.png"})
    EXPECT_TRUE(fs::exists(out / png)) << png;
  int now = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out / "runs")) ++now;
  EXPECT_EQ(now, folders) << "figs 4 and 5 read fig3's runs";

  // The appendix trains its learners at each N over the seeds too, and rates every seed's policy.
  r = run_cli("reproduce appendix --quick --seeds 3 --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, std::set<std::string>> seeds_of_cell;
  for (const auto& row : read_csv(out / "appendix" / "periodicity_importance_seeds.csv"))
    seeds_of_cell[row.at("arch") + "/" + row.at("N")].insert(row.at("seed_index"));
  EXPECT_EQ(seeds_of_cell.size(), cli::periodicity_learners(true).size() * cli::periodicity_wavelengths(true).size());
  for (const auto& [cell, idx] : seeds_of_cell) EXPECT_EQ(idx, (std::set<std::string>{"0", "1", "2"})) << cell;
  EXPECT_NE(read_file(out / "appendix" / "report.md").find("Over 3 seeds"), std::string::npos);
  int with_appendix = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out / "runs")) ++with_appendix;
  folders = with_appendix;

  // One seed again, in the same folder: the seed-0 runs are read back, nothing is trained.
  r = run_cli("reproduce fig3 --quick --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int after = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out / "runs")) ++after;
  EXPECT_EQ(after, folders);
  const Table single = read_csv(out / "fig3" / "fig3.csv");
  EXPECT_EQ(single.size(), seeds_of.size());
  for (const auto& row : single) {
    const std::string point = row.at("arch") + "/" + row.at("centers") + "/" + row.at("suckers");
    EXPECT_EQ(row.at("best_mean"), seed0_mean[point]) << point;
  }
  EXPECT_FALSE(fs::exists(out / "fig3" / "fig3_ensemble.csv")) << "a stale ensemble beside a single-seed fig3.csv";
  r = run_cli("reproduce fig4 --quick --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "fig4" / "fig4_seeds.csv")) << "stale seeds beside a single-seed fig4";
  EXPECT_EQ(read_file(out / "fig4" / "report.md").find("### Over seeds"), std::string::npos);
  std::error_code ec;
  fs::remove_all(root, ec);
}

}  // namespace
}  // namespace crawlerlab
