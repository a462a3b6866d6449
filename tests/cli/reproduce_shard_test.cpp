// `reproduce` trains as a sweep (ui/reproduce/plan.h): fig2 --quick made in one go, as the two
// shards of a job array then --merge, and under mpirun -np 2 gives the same files; --merge
// before every shard is done makes no figure.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "compare_outputs.h"
#include "run_cli.h"

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;

// Fails the test unless `b` holds exactly the files of `a` (wall times aside).
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const auto fa = comparable(a), fb = comparable(b);
  EXPECT_GT(fa.size(), 10u) << a;
  for (const auto& [rel, bytes] : fa) {
    const auto it = fb.find(rel);
    if (it == fb.end()) ADD_FAILURE() << rel << " is missing in " << b;
    else EXPECT_TRUE(it->second == bytes) << rel << " differs between " << a << " and " << b;
  }
  for (const auto& [rel, bytes] : fb)
    if (!fa.count(rel)) ADD_FAILURE() << rel << " is extra in " << b;
}

TEST(ReproduceShards, ShardsThenMergeAndMpiRanksGiveTheFilesOfOneRun) {
  const fs::path root = fresh_temp_dir("reproduce_shards");
  const std::string args = "reproduce fig2 --quick --out ";
  const fs::path one = root / "one", shards = root / "shards";
  CliResult r = run_cli(args + one.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = run_cli(args + shards.string() + " --shard 1/2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("shard 1/2 done"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(shards / "fig2")) << "a shard makes no figure";
  r = run_cli(args + shards.string() + " --merge");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("not trained yet"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(shards / "fig2")) << "--merge made a figure with runs missing";
  r = run_cli(args + shards.string() + " --shard 0/2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli(args + shards.string() + " --merge");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_outputs(one, shards);

#ifdef CRAWLERLAB_SANITIZED
  // Open MPI's plugins leak and are dlclose()d before LeakSanitizer reports (no module name to
  // suppress): the MPI case is the Release suite's.
  const bool mpi_case = false;
#else
  const bool mpi_case = CRAWLERLAB_TEST_MPI && std::system("command -v mpirun >/dev/null 2>&1") == 0;
#endif
  if (mpi_case) {
    const fs::path mpi = root / "mpi";
    // Open MPI refuses root without the flag; CI containers run as root.
    const std::string cmd = std::string("mpirun -np 2 --oversubscribe") + (::geteuid() == 0 ? " --allow-run-as-root " : " ") +
                            CRAWLERLAB_EXE + " " + args + mpi.string() + " >" + (root / "mpi.log").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    expect_same_outputs(one, mpi);
  } else {
    std::printf("no MPI in this build, no mpirun, or a sanitizer build: the MPI case is not run\n");
  }
  if (!HasFailure()) fs::remove_all(root);
}

}  // namespace
}  // namespace crawlerlab::testing
