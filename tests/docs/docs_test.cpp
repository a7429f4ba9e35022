// The docs say what the code does: docs/design.md's folder table is the include rule the
// code keeps, the attribute tables of docs/scene-format.md and docs/styles.md are the
// settings table's, and the project explains itself (no reference leads out of the repo).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "scene/settings.h"

namespace fs = std::filesystem;
using namespace inkline;

namespace {

const fs::path kRoot = INKLINE_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Layer {
  int level = 0;
  std::set<std::string> may_include;
};

// The rows between <!-- layers --> and <!-- /layers -->: | level | `folder/` | holds | `a/`, `b/` |
std::map<std::string, Layer> design_layers() {
  std::map<std::string, Layer> out;
  bool in = false;
  for (const std::string& l : lines_of(slurp(kRoot / "docs/design.md"))) {
    if (l == "<!-- layers -->") in = true;
    else if (l == "<!-- /layers -->") in = false;
    else if (in && l.rfind("| ", 0) == 0 && std::isdigit(uint8_t(l[2]))) {
      std::vector<std::string> cells;
      std::stringstream row(l.substr(1));
      for (std::string c; std::getline(row, c, '|');) cells.push_back(c);
      EXPECT_GE(cells.size(), 4u) << l;
      if (cells.size() < 4) continue;
      const std::smatch m = [&] {
        std::smatch r;
        std::regex_search(cells[1], r, std::regex("`([a-z_]+)/`"));
        return r;
      }();
      EXPECT_FALSE(m.empty()) << l;
      Layer layer;
      layer.level = std::stoi(cells[0]);
      const std::regex folder("`([a-z_]+)/`");
      for (auto it = std::sregex_iterator(cells[3].begin(), cells[3].end(), folder); it != std::sregex_iterator(); ++it)
        layer.may_include.insert((*it)[1].str());
      out[m[1].str()] = layer;
    }
  }
  return out;
}

// The folder of a source file under src/ or the top-level export/.
fs::path folder_path(const std::string& folder) {
  return folder == "export" ? kRoot / "export" : kRoot / "src" / folder;
}

}  // namespace

TEST(design, folders_include_only_lower_layers) {
  const std::map<std::string, Layer> layers = design_layers();
  ASSERT_GE(layers.size(), 13u) << "docs/design.md's folder table is missing or unreadable";
  // The table itself: a folder may include only folders on a lower level.
  for (const auto& [folder, layer] : layers)
    for (const std::string& other : layer.may_include) {
      ASSERT_TRUE(layers.count(other)) << folder << " lists " << other << ", which has no row";
      EXPECT_LT(layers.at(other).level, layer.level) << folder << " may include " << other;
    }
  // Every folder of src/ has a row.
  for (const auto& e : fs::directory_iterator(kRoot / "src")) {
    if (e.is_directory()) {
      EXPECT_TRUE(layers.count(e.path().filename().string())) << e.path() << " has no row";
    }
  }
  // Every include keeps to its folder's row.
  const std::regex include(R"re(^\s*#\s*include\s+"([a-z_]+)/)re");
  size_t checked = 0;
  for (const auto& [folder, layer] : layers) {
    for (const auto& e : fs::recursive_directory_iterator(folder_path(folder))) {
      const std::string ext = e.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      int n = 0;
      for (const std::string& l : lines_of(slurp(e.path()))) {
        ++n;
        std::smatch m;
        if (!std::regex_search(l, m, include)) continue;
        ++checked;
        const std::string to = m[1].str();
        EXPECT_TRUE(to == folder || layer.may_include.count(to))
            << fs::relative(e.path(), kRoot).string() << ":" << n << " includes " << to << "/";
      }
    }
  }
  EXPECT_GT(checked, 200u);
}

// Third-party headers stay in the folders docs/design.md gives them; OpenMesh and CGAL
// only in .cpp files (but scene/mesh.h, which is the Mesh type).
TEST(design, libraries_stay_in_their_folders) {
  struct Rule {
    std::regex pattern;
    std::set<std::string> folders;
    bool in_headers;
  };
  const std::vector<Rule> rules = {
      {std::regex(R"(#\s*include\s+<OpenMesh/)"), {"scene"}, false},
      {std::regex(R"(#\s*include\s+<CGAL/)"), {"geom", "scene", "stylize"}, false},
      {std::regex(R"(#\s*include\s+<GL/)"), {"raster"}, true},
      {std::regex(R"(#\s*include\s+<cairo)"), {"export"}, true},
      {std::regex(R"(#\s*include\s+<pugixml)"), {"scene", "export"}, true},
  };
  for (const auto& [folder, _] : design_layers())
    for (const auto& e : fs::recursive_directory_iterator(folder_path(folder))) {
      const std::string ext = e.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      const std::string text = slurp(e.path()), name = fs::relative(e.path(), kRoot).string();
      for (const Rule& r : rules) {
        if (!std::regex_search(text, r.pattern)) continue;
        EXPECT_TRUE(r.folders.count(folder)) << name;
        if (ext == ".h" && !r.in_headers) {
          EXPECT_EQ(name, "src/scene/mesh.h") << "a heavy library in a header";
        }
      }
    }
}

// Every attribute table of the scene-format and styles docs is the settings table's, once.
TEST(docs, settings_tables_match_the_table) {
  std::map<std::string, std::string> blocks;
  for (const char* doc : {"docs/scene-format.md", "docs/styles.md"}) {
    std::string cur, body;
    for (const std::string& l : lines_of(slurp(kRoot / doc))) {
      if (l.rfind("<!-- settings:", 0) == 0) {
        cur = l.substr(14, l.size() - 14 - 4);
        body.clear();
      } else if (l == "<!-- /settings -->" && !cur.empty()) {
        EXPECT_FALSE(blocks.count(cur)) << "<" << cur << "> is documented twice";
        blocks[cur] = body;
        cur.clear();
      } else if (!cur.empty()) {
        body += l + "\n";
      }
    }
  }
  for (const std::string& e : documented_elements()) {
    SCOPED_TRACE(e);
    ASSERT_TRUE(blocks.count(e)) << "no table of <" << e << "> in the docs";
    EXPECT_EQ(blocks[e], markdown_table(element_rows(e)))
        << "run docs/update-settings-tables.sh after changing src/scene/settings.cpp";
  }
  EXPECT_EQ(blocks.size(), documented_elements().size());
}

// "design.md" always means docs/design.md, and nothing the project documents points outside
// the repository.
TEST(docs, references_stay_in_the_repository) {
  ASSERT_TRUE(fs::exists(kRoot / "docs/design.md"));
  size_t files = 0;
  for (const char* dir : {"src", "export", "tests", "docs", "samples"})
    for (const auto& e : fs::recursive_directory_iterator(kRoot / dir)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".h" && ext != ".cpp" && ext != ".md" && ext != ".sh" && ext != ".xml" && ext != ".txt") continue;
      if (e.path().string().find("/samples/meshes/") != std::string::npos) continue;
      if (e.path() == kRoot / "tests/docs/docs_test.cpp") continue;  // names what it looks for
      ++files;
      int n = 0;
      for (const std::string& l : lines_of(slurp(e.path()))) {
        ++n;
        const std::string where = fs::relative(e.path(), kRoot).string() + ":" + std::to_string(n);
        for (size_t at = l.find("design.md"); at != std::string::npos; at = l.find("design.md", at + 1))
          EXPECT_TRUE(at >= 5 && l.compare(at - 5, 5, "docs/") == 0) << where << ": " << l;
        EXPECT_EQ(l.find("../shared"), std::string::npos) << where;
      }
    }
  for (const char* top : {"README.md", "CMakeLists.txt", "setup.sh"})
    EXPECT_EQ(slurp(kRoot / top).find("../shared"), std::string::npos) << top;
  EXPECT_GT(files, 100u);
}

// docs/reliability.md names every limit of core/limits.h (with what it bounds).
TEST(docs, reliability_lists_every_limit) {
  const std::string limits = slurp(kRoot / "src/core/limits.h"), doc = slurp(kRoot / "docs/reliability.md");
  const std::regex constant("constexpr [a-z0-9_:]+ (k[A-Za-z0-9]+) =");
  int n = 0;
  for (std::sregex_iterator it(limits.begin(), limits.end(), constant), end; it != end; ++it, ++n)
    EXPECT_NE(doc.find("`" + (*it)[1].str() + "`"), std::string::npos) << (*it)[1].str() << " is not in docs/reliability.md";
  EXPECT_GT(n, 10);
}
