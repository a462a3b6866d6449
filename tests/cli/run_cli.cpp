#include "run_cli.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace crawlerlab::testing {

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

fs::path fresh_temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("crawlerlab_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

CliResult run_cli(const std::string& args) {
  const fs::path d = fresh_temp_dir("cli_io");
  const std::string cmd = std::string(CRAWLERLAB_EXE) + " " + args + " >" + (d / "out").string() + " 2>" + (d / "err").string();
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(d / "out");
  r.err = slurp(d / "err");
  fs::remove_all(d);
  return r;
}

}  // namespace crawlerlab::testing
