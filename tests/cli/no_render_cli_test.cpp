// A build without the renderer (CRAWLERLAB_BUILD_RENDER=OFF): the commands that draw are
// listed, refuse with exit code 1 and a message that says why, and write nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_cli.h"

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

TEST(NoRenderCli, DrawingCommandsSayTheyAreNotBuilt) {
  const fs::path dir = testing::fresh_temp_dir("no_render");
  for (const char* args : {"video --policy pulse --seconds 1 --out OUT/v.mp4", "kymograph --steps 10 --out OUT/k.png",
                           "strip --frames 2 --out OUT/s.png", "ui --headless --frames 1 --export --out OUT/lab",
                           "reproduce fig3 --quick --out OUT/fig"}) {
    std::string a = args;
    a.replace(a.find("OUT"), 3, dir.string());
    const auto r = run_cli(a);
    EXPECT_EQ(r.exit_code, 1) << a << ": " << r.err;
    EXPECT_NE(r.err.find("built without the renderer"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(NoRenderCli, CommandsWithoutGlStillRun) {
  EXPECT_EQ(run_cli("simulate --suckers 5 --steps 100 --policy pulse --json").exit_code, 0);
}

}  // namespace
}  // namespace crawlerlab
