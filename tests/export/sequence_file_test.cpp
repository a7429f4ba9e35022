// SequenceFile: a PDF with a page per frame of write_frame's page size, an SVG with a group
// per frame shown in its turn; both byte-identical across runs, and nothing at the target
// until commit() (docs/design.md, "Errors").
#include "export/sequence_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "export/sequence_frames.h"
#include "export/write_frame.h"
#include "support/cli.h"
#include "support/scenes.h"

using namespace inkline;
using inkline::test::ring_frame;
using inkline::test::slurp;
namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 5;
constexpr double kFps = 4.0;  // [1/s]

void write_sequence(const std::string& path, int frames = kFrames, double fps = kFps) {
  SequenceFile seq(path, frames, fps);
  for (int i = 0; i < frames; ++i) seq.add(ring_frame(i));
  seq.finish();
  seq.commit();
}

// The names in a folder.
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// The standard output of a shell command.
std::string run(const std::string& command) { return test::run_shell(command).output; }

// Each "Page size:" (one page) or "Page N size:" (a range) of pdfinfo's report, in order.
std::vector<std::string> page_sizes(const std::string& pdfinfo_report) {
  std::vector<std::string> out;
  const std::regex size(R"(Page\s*\d*\s+size:\s+(.*))");
  std::istringstream in(pdfinfo_report);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_match(l, m, size)) out.push_back(m[1]);
  }
  return out;
}

}  // namespace

TEST(sequence_file, pdf_has_a_page_per_frame_of_the_single_frame_size) {
  if (!fs::exists("/usr/bin/pdfinfo")) GTEST_SKIP() << "pdfinfo is not installed: ./setup.sh test installs it";
  const std::string dir = test::fresh_dir("sequence-pdf");
  write_sequence(dir + "/seq.pdf");
  write_frame(ring_frame(0), dir + "/one.pdf");
  const std::string report = run("pdfinfo -f 1 -l " + std::to_string(kFrames) + " " + dir + "/seq.pdf");
  EXPECT_TRUE(std::regex_search(report, std::regex("\nPages:\\s+" + std::to_string(kFrames) + "\n"))) << report;
  const std::vector<std::string> single = page_sizes(run("pdfinfo " + dir + "/one.pdf"));
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0], "240 x 160 pts");
  const std::vector<std::string> pages = page_sizes(report);
  ASSERT_EQ(pages.size(), size_t(kFrames)) << report;
  for (const std::string& p : pages) EXPECT_EQ(p, single[0]);
}

TEST(sequence_file, the_same_frames_give_the_same_bytes) {
  const std::string dir = test::fresh_dir("sequence-det");
  for (const char* ext : {".pdf", ".svg"}) {
    write_sequence(dir + "/a" + ext);
    write_sequence(dir + "/b" + ext);
    const std::string a = slurp(dir + "/a" + ext);
    EXPECT_GT(a.size(), 1000u) << ext;
    EXPECT_EQ(a, slurp(dir + "/b" + ext)) << ext;
  }
  EXPECT_EQ(slurp(dir + "/a.pdf").substr(0, 5), "%PDF-");
}

TEST(sequence_file, a_frame_of_another_size_is_an_input_error_and_the_target_stays) {
  const std::string dir = test::fresh_dir("sequence-size");
  for (const char* name : {"/old.pdf", "/old.svg"}) {
    const std::string path = dir + name;
    write_frame(ring_frame(0), path);
    const std::string before = slurp(path);
    {
      SequenceFile seq(path, kFrames, kFps);
      seq.add(ring_frame(0));
      try {
        seq.add(ring_frame(1, 240, 161));
        ADD_FAILURE() << "no error for a frame of another size";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("240x161"), std::string::npos) << e.what();
      }
      EXPECT_EQ(slurp(path), before);
    }
    EXPECT_EQ(slurp(path), before) << name;
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{"old.pdf", "old.svg"}));  // no temporary left
}

TEST(sequence_file, without_finish_there_is_no_file_and_no_temporary) {
  const std::string dir = test::fresh_dir("sequence-unfinished");
  for (const char* ext : {".pdf", ".svg"}) {
    SequenceFile seq(dir + "/sub/seq" + ext, kFrames, kFps);  // makes the folder
    seq.add(ring_frame(0));
    seq.add(ring_frame(1));
    EXPECT_THROW(seq.finish(), InputError);  // 2 of 5 frames
    EXPECT_FALSE(fs::exists(dir + "/sub/seq" + ext));
  }
  EXPECT_TRUE(listing(dir + "/sub").empty());
}

TEST(sequence_file, an_existing_target_is_replaced_only_by_commit) {
  const std::string dir = test::fresh_dir("sequence-replace");
  for (const char* ext : {".pdf", ".svg"}) {
    const std::string path = dir + "/seq" + ext;
    write_frame(ring_frame(3), path);
    const std::string before = slurp(path);
    {
      SequenceFile seq(path, kFrames, kFps);
      for (int i = 0; i < kFrames; ++i) seq.add(ring_frame(i));
      EXPECT_EQ(slurp(path), before) << ext;  // complete but unfinished: destroyed
    }
    EXPECT_EQ(slurp(path), before) << ext;
    SequenceFile seq(path, kFrames, kFps);
    for (int i = 0; i < kFrames; ++i) seq.add(ring_frame(i));
    EXPECT_EQ(slurp(path), before) << ext;
    seq.finish();
    EXPECT_EQ(slurp(path), before) << ext;  // finished, not yet committed
    seq.commit();
    EXPECT_NE(slurp(path), before) << ext;
    EXPECT_EQ(seq.path(), path);
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{"seq.pdf", "seq.svg"}));
}

TEST(sequence_file, the_extension_picks_the_format) {
  const std::string dir = test::fresh_dir("sequence-ext");
  for (const char* name : {"/a.png", "/a.jpg", "/noext"}) {
    try {
      SequenceFile seq(dir + name, kFrames, kFps);
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir + name), std::string::npos) << e.what();
    }
  }
  write_sequence(dir + "/UPPER.PDF", 1);
  EXPECT_EQ(slurp(dir + "/UPPER.PDF").substr(0, 5), "%PDF-");
  write_sequence(dir + "/upper.SVG", 1);
  EXPECT_EQ(slurp(dir + "/upper.SVG").substr(0, 5), "<?xml");
  EXPECT_EQ(listing(dir), (std::set<std::string>{"UPPER.PDF", "upper.SVG"}));
}

TEST(sequence_file, an_unwritable_folder_is_an_input_error_naming_the_path) {
  const std::string dir = test::fresh_dir("sequence-unwritable");
  std::ofstream(dir + "/file") << "not a folder";
  const std::string path = dir + "/file/sub/seq.pdf";
  try {
    SequenceFile seq(path, kFrames, kFps);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(sequence_file, misuse_is_an_internal_error) {
  const std::string dir = test::fresh_dir("sequence-misuse");
  EXPECT_THROW(SequenceFile(dir + "/a.pdf", 0, kFps), InternalError);
  EXPECT_THROW(SequenceFile(dir + "/a.svg", kFrames, 0.0), InternalError);
  EXPECT_THROW(SequenceFile(dir + "/a.svg", kFrames, std::nan("")), InternalError);
  for (const char* ext : {".pdf", ".svg"}) {
    SequenceFile seq(dir + "/b" + ext, 2, kFps);
    seq.add(ring_frame(0));
    if (std::string(ext) == ".svg") {
      EXPECT_THROW(seq.add(ring_frame(0)), InternalError);  // number 1 again
    }
    seq.add(ring_frame(1));
    EXPECT_THROW(seq.add(ring_frame(2)), InternalError);  // a third of 2
    EXPECT_THROW(seq.commit(), InternalError);  // not finished
    seq.finish();
    EXPECT_THROW(seq.finish(), InternalError);
    EXPECT_THROW(seq.add(ring_frame(3)), InternalError);
    seq.commit();
    EXPECT_THROW(seq.commit(), InternalError);
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{"b.pdf", "b.svg"}));
}

namespace {

// The interval of a cycle, as fractions of it, during which an <animate> of visibility with
// discrete values shows its element: [begin, end).
std::pair<double, double> visible_interval(pugi::xml_node animate) {
  std::vector<std::string> values;
  std::vector<double> times;
  std::istringstream v(animate.attribute("values").value()), t(animate.attribute("keyTimes").value());
  for (std::string s; std::getline(v, s, ';');) values.push_back(s);
  for (std::string s; std::getline(t, s, ';');) times.push_back(std::stod(s));
  EXPECT_EQ(values.size(), times.size());
  for (size_t i = 0; i < values.size() && i < times.size(); ++i)
    if (values[i] == "visible") return {times[i], i + 1 < times.size() ? times[i + 1] : 1.0};
  return {-1, -1};
}

}  // namespace

TEST(sequence_file, svg_has_a_group_per_frame_shown_in_its_turn) {
  const std::string dir = test::fresh_dir("sequence-svg");
  write_sequence(dir + "/seq.svg");
  pugi::xml_document doc, one;
  ASSERT_TRUE(doc.load_file((dir + "/seq.svg").c_str()));
  write_frame(ring_frame(0), dir + "/one.svg");
  ASSERT_TRUE(one.load_file((dir + "/one.svg").c_str()));
  // The root as the single-frame SVG's: px and viewBox.
  const pugi::xml_node root = doc.document_element(), one_root = one.document_element();
  for (const char* a : {"width", "height", "viewBox", "version", "xmlns"})
    EXPECT_STREQ(root.attribute(a).value(), one_root.attribute(a).value()) << a;
  EXPECT_STREQ(root.attribute("width").value(), "240px");
  // Ids unique in the whole file; exactly one frame group per frame.
  std::set<std::string> ids;
  for (const pugi::xpath_node& n : doc.select_nodes("//*[@id]"))
    EXPECT_TRUE(ids.insert(n.node().attribute("id").value()).second) << n.node().attribute("id").value();
  std::vector<pugi::xml_node> groups;
  for (const pugi::xpath_node& n : doc.select_nodes("//g[@id]"))
    if (std::regex_match(n.node().attribute("id").value(), std::regex("frame-[0-9]{4,}"))) groups.push_back(n.node());
  ASSERT_EQ(groups.size(), size_t(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    SCOPED_TRACE(k);
    const pugi::xml_node g = groups[k];
    EXPECT_EQ(std::string(g.attribute("id").value()), "frame-000" + std::to_string(k + 1));
    // Cairo's paths of this frame, as many as its own SVG has.
    write_frame(ring_frame(k), dir + "/f.svg");
    pugi::xml_document single;
    ASSERT_TRUE(single.load_file((dir + "/f.svg").c_str()));
    const size_t paths = g.select_nodes(".//path").size();
    EXPECT_EQ(paths, single.select_nodes("//path").size());
    EXPECT_EQ(paths, size_t(test::kRingStrokes + k + 3));
    // Shown during [k, k + 1) / fps of each cycle of kFrames / fps s, hidden when not playing
    // (but the first frame).
    const pugi::xml_node a = g.child("animate");
    ASSERT_TRUE(a);
    EXPECT_STREQ(a.attribute("attributeName").value(), "visibility");
    EXPECT_STREQ(a.attribute("calcMode").value(), "discrete");
    EXPECT_STREQ(a.attribute("repeatCount").value(), "indefinite");
    EXPECT_DOUBLE_EQ(std::stod(a.attribute("dur").value()), kFrames / kFps);
    EXPECT_EQ(std::string(a.attribute("dur").value()).back(), 's');
    const auto [begin, end] = visible_interval(a);
    EXPECT_DOUBLE_EQ(begin * kFrames, k);
    EXPECT_DOUBLE_EQ(end * kFrames, k + 1);
    EXPECT_STREQ(g.attribute("visibility").value(), k == 0 ? "" : "hidden");
  }
}

TEST(sequence_file, svg_frame_ids_pad_the_frame_number) {
  const std::string dir = test::fresh_dir("sequence-ids");
  SequenceFile seq(dir + "/seq.svg", 2, kFps);
  Frame a = ring_frame(0), b = ring_frame(1);
  a.number = 7;
  b.number = 12345;
  seq.add(a);
  seq.add(b);
  seq.finish();
  seq.commit();
  const std::string svg = slurp(dir + "/seq.svg");
  EXPECT_NE(svg.find("<g id=\"frame-0007\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"frame-12345\""), std::string::npos);
  EXPECT_EQ(svg.find("\"surface1\""), std::string::npos);  // Cairo's group renamed per frame
}
