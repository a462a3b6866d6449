// The bad-input catalogue: every row of data/bad_inputs.tsv is one bad command line, run in a
// scratch folder of its own. It must exit with the row's code (2 for bad input), say the row's
// word on stderr (the option or field at fault), leave the row's output path absent and the
// scratch folder exactly as it was: bad input writes nothing, not even an empty folder, and
// removes nothing, not even a symbolic link that leads nowhere.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.h"

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string name;
  int exit_code = 0;
  std::string word;    // stderr must contain it
  std::string absent;  // must not exist in the scratch folder afterwards; empty: none
  bool needs_render = false;
  std::string args;
};

// Shown by GoogleTest for a failing row instead of the struct's bytes.
void PrintTo(const BadInput& r, std::ostream* os) { *os << r.name << ": crawlerlab " << r.args; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    f.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return f;
    start = tab + 1;
  }
}

// The rows of the table; a malformed row becomes a row that fails, named after its line.
std::vector<BadInput> load_catalogue() {
  std::vector<BadInput> rows;
  std::ifstream in(CRAWLERLAB_BAD_INPUTS_TSV);
  if (!in) {
    rows.push_back({"table_missing", -100, "", "", false, ""});
    return rows;
  }
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const auto f = split_tabs(line);
    BadInput r;
    if (f.size() != 6) {
      r.name = "malformed_line_" + std::to_string(line_no);
      r.exit_code = -100;
      rows.push_back(r);
      continue;
    }
    r.name = f[0];
    r.exit_code = std::atoi(f[1].c_str());
    r.word = f[2];
    r.absent = f[3] == "-" ? "" : f[3];
    r.needs_render = f[4] == "render";
    r.args = f[5];
    rows.push_back(r);
  }
  return rows;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

// Everything under `dir`: relative path -> contents ("<dir>" for a folder, "<link to T>" for a
// symbolic link, never followed: a dangling or looping one is recorded like any other).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    // Lexically: fs::relative() resolves links, and a looping one throws.
    const std::string rel = e.path().lexically_relative(dir).string();
    const fs::file_status st = e.symlink_status();
    if (fs::is_symlink(st)) m[rel] = "<link to " + fs::read_symlink(e.path()).string() + ">";
    else m[rel] = fs::is_directory(st) ? std::string("<dir>") : slurp(e.path());
  }
  return m;
}

// The scratch folder of a row: a file, empty folders (two named like outputs), a completed run,
// and symbolic links (dangling, looping, and one to adir), the things bad command lines point at.
fs::path make_scratch(const std::string& name) {
  const fs::path d = fresh_temp_dir("bad_input_" + name);
  std::ofstream(d / "afile") << "a file, not a folder\n";
  for (const char* sub : {"adir", "adir.mp4", "adir.png"}) fs::create_directory(d / sub);
  for (const char* link : {"dang", "dang.png", "dang.mp4"}) fs::create_symlink("nowhere", d / link);
  for (const char* link : {"loop", "loop.png", "loop.mp4"}) fs::create_symlink(link, d / link);
  fs::create_directory_symlink("adir", d / "alink");
  fs::copy(fs::path(CRAWLERLAB_BAD_INPUTS_DIR) / "run_complete", d / "run_done", fs::copy_options::recursive);
  return d;
}

class BadInputCatalogue : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCatalogue, ExitsWithItsCodeNamesTheCulpritAndWritesNothing) {
  const BadInput& r = GetParam();
  ASSERT_NE(r.exit_code, -100) << "bad_inputs.tsv: " << r.name << " (expected 6 tab-separated columns)";
#ifndef CRAWLERLAB_TEST_WITH_RENDER
  if (r.needs_render) GTEST_SKIP() << "built without the renderer";
#endif
  const fs::path scratch = make_scratch(r.name);
  const fs::path logs = fresh_temp_dir("bad_input_logs_" + r.name);
  const auto before = snapshot(scratch);

  std::string args = r.args;
  replace_all(args, "{DATA}", CRAWLERLAB_BAD_INPUTS_DIR);
  replace_all(args, "{SRC}", CRAWLERLAB_SOURCE_DIR);
  replace_all(args, "{TINY}", tiny_training());
  // Bounds on each row: a bad input that runs forever or allocates without end (an unbounded
  // --steps) fails its row (exit code 124, or 1 on bad_alloc) instead of hanging the suite or
  // exhausting the machine's memory. 4 GiB of address space is ample for every command.
#ifdef CRAWLERLAB_SANITIZED
  // Under ASan (which reserves terabytes of address space for its shadow) no address-space
  // bound, and a longer clock: the instrumented binary is several times slower.
  const std::string limits = "LP_NUM_THREADS=1 timeout -k 5 90 ";
#else
  const std::string limits = "ulimit -v 4194304 && LP_NUM_THREADS=1 timeout -k 5 20 ";
#endif
  const std::string cmd = "cd '" + scratch.string() + "' && " + limits +
                          CRAWLERLAB_EXE + " " +
                          args + " >'" + (logs / "out").string() + "' 2>'" + (logs / "err").string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::string err = slurp(logs / "err");
  fs::remove_all(logs);

  EXPECT_EQ(code, r.exit_code) << "crawlerlab " << args << "\nstderr: " << err;
  EXPECT_NE(err.find(r.word), std::string::npos) << "stderr does not name '" << r.word << "': " << err;
  if (!r.absent.empty()) {
    EXPECT_FALSE(fs::exists(fs::symlink_status(scratch / r.absent))) << r.absent << " was left behind";
  }
  const auto after = snapshot(scratch);
  for (const auto& [path, content] : after) {
    const auto it = before.find(path);
    if (it == before.end()) ADD_FAILURE() << "left behind: " << path;
    else if (it->second != content) ADD_FAILURE() << "changed: " << path;
  }
  for (const auto& [path, content] : before)
    if (!after.count(path)) ADD_FAILURE() << "removed: " << path;
  fs::remove_all(scratch);
}

INSTANTIATE_TEST_SUITE_P(Rows, BadInputCatalogue, ::testing::ValuesIn(load_catalogue()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

}  // namespace
}  // namespace crawlerlab::testing
