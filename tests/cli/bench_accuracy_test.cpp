// inkline bench-accuracy as a user runs it: both tables, and the exact mode's drawn paths as
// exact as its segments on the four sample meshes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.h"
#include "support/scenes.h"

using namespace inkline::test;

namespace {

// The cells of a Markdown table row, trimmed.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row);
  std::string cell;
  std::getline(in, cell, '|');  // before the first bar
  while (std::getline(in, cell, '|')) {
    const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return out;
}

}  // namespace

TEST(bench_accuracy, drawn_paths_of_the_exact_mode_are_exact_on_the_sample_meshes) {
  if (!sample_geometry("armadillo")) GTEST_SKIP() << "samples/meshes missing: run samples/fetch-meshes.sh";
  const std::string dir = fresh_dir("bench_accuracy");
  const CommandRun r = run_inkline("bench-accuracy --sizes 512 --scales 1 --reps 1 --out t.md", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  std::stringstream md(slurp(dir + "/t.md"));
  std::string line;
  bool drawn = false;
  int exact_rows = 0, id_rows = 0;
  while (std::getline(md, line)) {
    if (line.rfind("Drawn paths", 0) == 0) drawn = true;
    if (!drawn || line.rfind("| ", 0) != 0 || line.find("mesh") != std::string::npos) continue;
    const std::vector<std::string> c = cells(line);
    ASSERT_EQ(c.size(), 16u) << line;  // mesh size mode paths, then P R F1 at 0.05 0.25 0.5 1
    SCOPED_TRACE(line);
    EXPECT_GT(std::atoi(c[3].c_str()), 0);
    if (c[2] == "exact") {
      ++exact_rows;
      EXPECT_GE(std::atof(c[6].c_str()), 0.999);  // F1 at 0.05 px against its own segments
    } else {
      ++id_rows;
      EXPECT_GT(std::atof(c[15].c_str()), 0.99);  // F1 at 1 px against the exact paths
    }
  }
  EXPECT_EQ(exact_rows, 4);
  EXPECT_EQ(id_rows, 4);
}
