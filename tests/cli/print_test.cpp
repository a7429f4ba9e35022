// Print-ready output (issue "Print- and plotter-ready output"): Inkscape layers by mesh and
// kind, paper sizes and true scale measured in the files as a user's tools read them
// (pugixml, pdfinfo, pdftocairo), standard views, metadata, and the options' errors.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>

#include <pugixml.hpp>

#include "support/cli.h"
#include "support/scenes.h"
#include "support/svg_paths.h"

namespace fs = std::filesystem;
using inkline::test::fresh_dir;
using inkline::test::run_inkline;
using inkline::test::run_shell;

namespace {

const std::string kFandisk = INKLINE_SOURCE_DIR "/samples/meshes/fandisk.off";

// A box of sides x, y, z model units from the origin (a cube of side x), as OFF.
std::string write_cube(const std::string& dir, double x, double y = 0, double z = 0) {
  if (y == 0) y = z = x;
  const std::string path = dir + "/cube.off";
  std::ofstream f(path);
  f << "OFF\n8 12 0\n";
  for (int i = 0; i < 8; ++i)
    f << x * ((i == 1 || i == 2 || i == 5 || i == 6) ? 1 : 0) << ' ' << y * ((i == 2 || i == 3 || i == 6 || i == 7) ? 1 : 0)
      << ' ' << z * (i >= 4 ? 1 : 0) << '\n';
  f << "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
  return path;
}

// The bounding box of every path point of an SVG, in its user units (the viewBox's).
struct Box {
  glm::dvec2 lo{INFINITY}, hi{-INFINITY};
  glm::dvec2 size() const { return hi - lo; }
};
Box svg_box(const std::string& file) {
  Box b;
  for (const auto& p : inkline::test::svg_paths(file))
    for (const auto& sub : p.subpaths)
      for (const glm::dvec2& q : sub) b.lo = glm::min(b.lo, q), b.hi = glm::max(b.hi, q);
  return b;
}

// A length with its unit ("210mm", "8.5in") in mm.
double to_mm(const std::string& v) {
  const double x = std::stod(v);
  if (v.size() > 2 && v.substr(v.size() - 2) == "in") return x * 25.4;
  EXPECT_EQ(v.substr(v.size() - 2), "mm") << v;
  return x;
}

struct SvgPage {
  double width_mm = 0, height_mm = 0, view_w = 0, view_h = 0;
  double mm_per_unit() const { return width_mm / view_w; }
};
SvgPage svg_page(const std::string& file) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(file.c_str()));
  const pugi::xml_node svg = doc.child("svg");
  SvgPage p;
  p.width_mm = to_mm(svg.attribute("width").value());
  p.height_mm = to_mm(svg.attribute("height").value());
  double x = 0, y = 0;
  std::sscanf(svg.attribute("viewBox").value(), "%lf %lf %lf %lf", &x, &y, &p.view_w, &p.view_h);
  EXPECT_NEAR(p.height_mm / p.view_h, p.mm_per_unit(), 1e-12) << "the viewBox keeps the page's aspect";
  return p;
}

// pdfinfo's page size [pt].
glm::dvec2 pdf_page_pt(const std::string& file) {
  const auto r = run_shell("pdfinfo '" + file + "'");
  std::smatch m;
  const std::regex re("Page size:\\s+([0-9.]+) x ([0-9.]+) pts");
  EXPECT_TRUE(std::regex_search(r.output, m, re)) << r.output;
  return m.size() == 3 ? glm::dvec2(std::stod(m[1]), std::stod(m[2])) : glm::dvec2(0.0);
}

// The dark pixels of a PNG (below half grey), as a mask.
struct Ink {
  int w = 0, h = 0;
  std::vector<uint8_t> mask;
  size_t dark = 0;
  bool at(int x, int y) const { return x >= 0 && y >= 0 && x < w && y < h && mask[size_t(y) * w + x]; }
};
Ink ink_of(const std::string& png) {
  Ink ink;
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    ADD_FAILURE() << "cannot read " << png;
    cairo_surface_destroy(s);
    return ink;
  }
  ink.w = cairo_image_surface_get_width(s), ink.h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  ink.mask.assign(size_t(ink.w) * ink.h, 0);
  for (int y = 0; y < ink.h; ++y)
    for (int x = 0; x < ink.w; ++x) {
      uint32_t px;
      std::memcpy(&px, data + size_t(y) * stride + 4 * size_t(x), 4);
      const int g = int((px >> 8) & 0xff), a = int(px >> 24);  // premultiplied on white below
      const int grey = g + (255 - a);
      if (grey < 128) ink.mask[size_t(y) * ink.w + x] = 1, ++ink.dark;
    }
  cairo_surface_destroy(s);
  return ink;
}
// The share of a's dark pixels with a dark pixel of b within 1 px (3 × 3).
double near_share(const Ink& a, const Ink& b) {
  if (a.w != b.w || a.h != b.h) return 0.0;
  size_t near = 0;
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x) {
      if (!a.at(x, y)) continue;
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dx = -1; dx <= 1 && !found; ++dx) found = b.at(x + dx, y + dy);
      near += found;
    }
  return a.dark ? double(near) / a.dark : 0.0;
}

bool have(const std::string& program) { return run_shell("command -v " + program + " >/dev/null").code == 0; }

}  // namespace

TEST(print, a_100_mm_cube_at_1_to_2_measures_50_mm_in_the_svg_and_the_pdf) {
  const std::string dir = fresh_dir("print-scale");
  const std::string cube = write_cube(dir, 100.0);
  const auto r = run_inkline("render '" + cube + "' --view front --units mm --scale 1:2 --page A4 -o c.svg -o c.pdf", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const SvgPage page = svg_page(dir + "/c.svg");
  EXPECT_NEAR(page.width_mm, 210.0, 0.01);
  EXPECT_NEAR(page.height_mm, 297.0, 0.01);
  const Box b = svg_box(dir + "/c.svg");
  EXPECT_NEAR(b.size().x * page.mm_per_unit(), 50.0, 0.01);
  EXPECT_NEAR(b.size().y * page.mm_per_unit(), 50.0, 0.01);
  // Centred on the page.
  EXPECT_NEAR((b.lo.x + b.hi.x) / 2 * page.mm_per_unit(), 105.0, 0.5);
  EXPECT_NEAR((b.lo.y + b.hi.y) / 2 * page.mm_per_unit(), 148.5, 0.5);

  const glm::dvec2 pt = pdf_page_pt(dir + "/c.pdf");
  EXPECT_NEAR(pt.x * 25.4 / 72, 210.0, 0.01);
  EXPECT_NEAR(pt.y * 25.4 / 72, 297.0, 0.01);
  if (!have("pdftocairo")) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  // The PDF as poppler reads it back: its drawing, in points, measures 50 mm too.
  ASSERT_EQ(run_shell("cd '" + dir + "' && pdftocairo -svg c.pdf back.svg").code, 0);
  const Box pb = svg_box(dir + "/back.svg");
  EXPECT_NEAR(pb.size().x * 25.4 / 72, 50.0, 0.01);
  EXPECT_NEAR(pb.size().y * 25.4 / 72, 50.0, 0.01);
}

TEST(print, pages_have_their_size_in_both_files) {
  const std::string dir = fresh_dir("print-pages");
  struct Case {
    std::string args;
    double w_mm, h_mm;
    const char* unit;
  };
  for (const Case& c : {Case{"--page A4", 210, 297, "mm"}, Case{"--page A4 --landscape", 297, 210, "mm"},
                        Case{"--page A3", 297, 420, "mm"}, Case{"--page A5", 148, 210, "mm"},
                        Case{"--page letter", 215.9, 279.4, "in"}, Case{"--page tabloid --landscape", 431.8, 279.4, "in"},
                        Case{"--page 120x80mm --margin 5mm", 120, 80, "mm"}, Case{"--page 4x6in --margin 0.25in", 101.6, 152.4, "in"}}) {
    SCOPED_TRACE(c.args);
    const auto r = run_inkline("render '" + kFandisk + "' " + c.args + " -o p.svg -o p.pdf", dir);
    ASSERT_EQ(r.code, 0) << r.output;
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file((dir + "/p.svg").c_str()));
    const std::string width = doc.child("svg").attribute("width").value();
    EXPECT_EQ(width.substr(width.size() - 2), c.unit);
    const SvgPage page = svg_page(dir + "/p.svg");
    EXPECT_NEAR(page.width_mm, c.w_mm, 0.01);
    EXPECT_NEAR(page.height_mm, c.h_mm, 0.01);
    const glm::dvec2 pt = pdf_page_pt(dir + "/p.pdf");
    EXPECT_NEAR(pt.x * 25.4 / 72, c.w_mm, 0.01);
    EXPECT_NEAR(pt.y * 25.4 / 72, c.h_mm, 0.01);
    // Fitted into the printable area: inside the margins, touching them one way.
    const Box b = svg_box(dir + "/p.svg");
    const double margin = c.args.find("5mm") != std::string::npos ? 5 : c.args.find("0.25in") != std::string::npos ? 6.35 : 10;
    const double k = page.mm_per_unit();
    EXPECT_GE(b.lo.x * k, margin - 0.01);
    EXPECT_GE(b.lo.y * k, margin - 0.01);
    EXPECT_LE(b.hi.x * k, c.w_mm - margin + 0.01);
    EXPECT_LE(b.hi.y * k, c.h_mm - margin + 0.01);
  }
}

TEST(print, svg_layers_are_inkscape_layers_by_kind_in_a_stable_order) {
  const std::string dir = fresh_dir("print-layers");
  const auto r = run_inkline("render '" + kFandisk + "' --hatch --hatch-density 0.2 --lines all --title 'Fan disk' "
                             "--description 'A & B <test>' -o l.svg", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir + "/l.svg").c_str()));
  const pugi::xml_node svg = doc.child("svg");
  EXPECT_STREQ(svg.attribute("xmlns:inkscape").value(), "http://www.inkscape.org/namespaces/inkscape");
  EXPECT_STREQ(svg.child_value("title"), "Fan disk");
  EXPECT_STREQ(svg.child_value("desc"), "A & B <test>");
  EXPECT_STREQ(svg.child("metadata").child("rdf:RDF").child("cc:Work").child_value("dc:title"), "Fan disk");
  std::vector<std::string> ids;
  for (pugi::xml_node g : svg.children("g")) {
    EXPECT_STREQ(g.attribute("inkscape:groupmode").value(), "layer");
    EXPECT_STREQ(g.attribute("inkscape:label").value(), g.attribute("id").value());
    ids.push_back(g.attribute("id").value());
    for (pugi::xml_node c : g.children()) EXPECT_STREQ(c.name(), "path") << "a layer holds its paths only";
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"hatching", "crease", "silhouette"})) << "the fandisk has no borders";
  for (pugi::xml_node c : svg.children())
    EXPECT_TRUE(std::string(c.name()) == "g" || std::string(c.name()) == "title" || std::string(c.name()) == "desc" ||
                std::string(c.name()) == "metadata")
        << c.name();
}

TEST(print, every_line_is_in_the_layer_of_its_kind) {
  // The crease layer of a drawing of every kind holds the lines a drawing of creases alone
  // has (paths keep to one kind; the overlap correction between kinds may drop a little).
  const std::string dir = fresh_dir("print-kinds");
  ASSERT_EQ(run_inkline("render '" + kFandisk + "' --lines all -o all.svg", dir).code, 0);
  ASSERT_EQ(run_inkline("render '" + kFandisk + "' --lines crease -o crease.svg", dir).code, 0);
  ASSERT_EQ(run_inkline("render '" + kFandisk + "' --lines silhouette -o sil.svg", dir).code, 0);
  // inkline diff reads every path of a file; keep one layer of all.svg by rewriting it.
  for (const std::string& layer : {std::string("crease"), std::string("silhouette")}) {
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file((dir + "/all.svg").c_str()));
    pugi::xml_node svg = doc.child("svg");
    for (pugi::xml_node g = svg.child("g"); g;) {
      pugi::xml_node next = g.next_sibling("g");
      if (layer != g.attribute("id").value()) svg.remove_child(g);
      g = next;
    }
    ASSERT_TRUE(doc.save_file((dir + "/only-" + layer + ".svg").c_str()));
    const std::string alone = layer == "crease" ? "crease.svg" : "sil.svg";
    const auto d = run_inkline("diff only-" + layer + ".svg " + alone + " --tol 1", dir);
    EXPECT_EQ(d.code, 0) << layer << ": " << d.output;
  }
}

TEST(print, inkscape_sees_every_layer_and_exports_each_alone) {
  if (!have("inkscape")) GTEST_SKIP() << "inkscape is not installed (./setup.sh test installs it)";
  const std::string dir = fresh_dir("print-inkscape");
  ASSERT_EQ(run_inkline("render '" + kFandisk + "' --lines all --hatch --hatch-density 0.2 -o l.svg", dir).code, 0);
  const std::string inkscape = "cd '" + dir + "' && HOME='" + dir + "' inkscape ";
  const auto q = run_shell(inkscape + "--query-all l.svg 2>/dev/null");
  ASSERT_EQ(q.code, 0) << q.output;
  for (const char* id : {"hatching", "crease", "silhouette"}) {
    SCOPED_TRACE(id);
    EXPECT_NE(q.output.find(std::string("\n") + id + ","), std::string::npos) << q.output.substr(0, 400);
    const std::string png = std::string("inkscape-") + id + ".png";
    const auto e = run_shell(inkscape + "l.svg --export-id=" + id + " --export-id-only --export-type=png "
                             "--export-area-page --export-background=white --export-background-opacity=1 "
                             "--export-filename=" + png + " 2>&1");
    ASSERT_EQ(e.code, 0) << e.output;
    const Ink theirs = ink_of(dir + "/" + png);
    ASSERT_GT(theirs.dark, 100u) << "a non-empty picture";
    if (std::string(id) == "hatching") continue;  // hatching alone (--lines none) would not stop at the lines
    // Against inkline's own PNG of that kind alone: the ink of each within 1 px of the other's.
    ASSERT_EQ(run_inkline("render '" + kFandisk + "' --lines " + id + " -o alone.png", dir).code, 0);
    const Ink ours = ink_of(dir + "/alone.png");
    EXPECT_GE(near_share(theirs, ours), 0.97);
    EXPECT_GE(near_share(ours, theirs), 0.97);
  }
}

TEST(print, standard_views_look_along_the_axes) {
  // The cube from the front is a square; from iso its outline is a hexagon whose width is
  // √2 times the side (orthographic), seen from the +x, −y, +z octant.
  const std::string dir = fresh_dir("print-views");
  const std::string cube = write_cube(dir, 1.0);
  for (const char* view : {"front", "back", "left", "right", "top", "bottom"}) {
    SCOPED_TRACE(view);
    ASSERT_EQ(run_inkline("render '" + cube + "' --view " + view + " --size 400x400 -o v.svg", dir).code, 0);
    const Box b = svg_box(dir + "/v.svg");
    EXPECT_NEAR(b.size().x, b.size().y, 0.01) << "a square";
  }
  ASSERT_EQ(run_inkline("render '" + cube + "' --view iso --size 400x400 -o iso.svg", dir).code, 0);
  const Box b = svg_box(dir + "/iso.svg");
  // Width of the iso hexagon: √2 (face diagonal); height: 2·√(2/3) (the projected body diagonal's span).
  EXPECT_NEAR(b.size().x / b.size().y, std::sqrt(2.0) / (2.0 * std::sqrt(2.0 / 3.0)), 0.01);
  // A 1 × 2 × 3 box: each view shows the two sides across its axes (z up: front x by z, right
  // y by z, top x by y); with --up 0,1,0 (y up) the front view looks along −z: x by y.
  const std::string box = write_cube(dir, 1.0, 2.0, 3.0);
  struct Case {
    std::string args;
    double aspect;  // width / height
  };
  for (const Case& c : {Case{"--view front", 1.0 / 3.0}, Case{"--view right", 2.0 / 3.0}, Case{"--view top", 1.0 / 2.0},
                        Case{"--view left", 2.0 / 3.0}, Case{"--view front --up 0,1,0", 1.0 / 2.0},
                        Case{"--view right --up 0,1,0", 3.0 / 2.0}, Case{"--view top --up 0,1,0", 1.0 / 3.0}}) {
    SCOPED_TRACE(c.args);
    ASSERT_EQ(run_inkline("render '" + box + "' " + c.args + " --size 400x400 -o b.svg", dir).code, 0);
    const Box bb = svg_box(dir + "/b.svg");
    EXPECT_NEAR(bb.size().x / bb.size().y, c.aspect, 0.01);
  }
}

TEST(print, a_true_scale_that_falls_off_the_page_warns_with_the_size_it_needs) {
  const std::string dir = fresh_dir("print-warn");
  const std::string cube = write_cube(dir, 1000.0);  // 1 m
  const auto r = run_inkline("render '" + cube + "' --view front --units mm --scale 1:2 --page A4 -o w.svg", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: at 1:2 the drawing is 500.0 × 500.0 mm and the printable area is 190.0 × 277.0 mm"),
            std::string::npos)
      << r.output;
  const auto fit = run_inkline("render '" + cube + "' --view front --page A4 -o w2.svg", dir);
  EXPECT_EQ(fit.code, 0);
  EXPECT_EQ(fit.output.find("warning"), std::string::npos) << fit.output;
}

TEST(print, bad_paper_options_exit_2_with_one_line_and_write_nothing) {
  const std::string dir = fresh_dir("print-bad");
  const std::string cube = write_cube(dir, 100.0);
  struct Case {
    std::string args, words;
  };
  for (const Case& c : {Case{"--page B7", "'--page': expected a paper"}, Case{"--page 0x100mm", "'--page': expected a paper"},
                        Case{"--page 100x100cm", "'--page': expected a paper"},
                        Case{"--page A5 --margin 80mm", "is smaller than its margins"},
                        Case{"--margin -1mm --page A4", "'--margin': expected a length"},
                        Case{"--margin 3furlongs --page A4", "'--margin': expected a length"},
                        Case{"--scale 1:0 --units mm --view front", "'--scale': expected a scale"},
                        Case{"--scale x --units mm --view front", "'--scale': expected a scale"},
                        Case{"--scale 1:2 --view front", "'--scale' needs '--units'"},
                        Case{"--units mm", "give a scale too"},
                        Case{"--units parsec --scale 1:2", "'--units': expected one of"},
                        Case{"--scale 1:2 --units mm", "needs an orthographic camera"},
                        Case{"--scale 1:2 --units mm --view front --page A4 --fit-page", "give one of them"},
                        Case{"--fit-page", "'--fit-page' needs a page"}, Case{"--landscape", "'--landscape' needs a page"},
                        Case{"--view sideways", "'--view': expected one of"},
                        Case{"--title \"$(printf 'a\\377')\"", "'--title': must be UTF-8 text"},
                        Case{"--description \"$(printf 'a\\001b')\"", "'--description': must be UTF-8 text"}}) {
    SCOPED_TRACE(c.args);
    const auto r = run_inkline("render '" + cube + "' " + c.args + " -o bad.svg", dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.words), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/bad.svg"));
  }
}

namespace {
// The bounding box of the paths in each layer whose id starts with prefix.
Box layer_box(const std::string& file, const std::string& prefix) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(file.c_str()));
  Box b;
  for (pugi::xml_node g : doc.child("svg").children("g")) {
    if (std::string(g.attribute("id").value()).rfind(prefix, 0) != 0) continue;
    for (pugi::xml_node p : g.children("path")) {
      const std::vector<double> v = inkline::test::svg_numbers(p.attribute("d").value());
      for (size_t i = 0; i + 1 < v.size(); i += 2) b.lo = glm::min(b.lo, {v[i], v[i + 1]}), b.hi = glm::max(b.hi, {v[i], v[i + 1]});
    }
  }
  return b;
}
}  // namespace

TEST(print, a_sheet_lays_out_four_views_aligned_in_first_or_third_angle) {
  const std::string dir = fresh_dir("print-sheet");
  const std::string box = write_cube(dir, 1.0, 2.0, 3.0);
  for (const char* angle : {"first", "third"}) {
    SCOPED_TRACE(angle);
    const auto r = run_inkline("render '" + box + "' --sheet --sheet-angle " + angle + " --page A4 --landscape -o s.svg", dir);
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string f = dir + "/s.svg";
    const Box front = layer_box(f, "front-"), top = layer_box(f, "top-"), right = layer_box(f, "right-"), iso = layer_box(f, "iso-");
    for (const Box* b : {&front, &top, &right, &iso}) ASSERT_TRUE(std::isfinite(b->lo.x));
    // One scale: the front is 1 × 3, the top 1 × 2, the right 2 × 3 (z up), and they line up.
    EXPECT_NEAR(front.size().x / front.size().y, 1.0 / 3.0, 0.01);
    EXPECT_NEAR(top.size().y / front.size().x, 2.0, 0.01);
    EXPECT_NEAR(right.size().x / front.size().x, 2.0, 0.01);
    EXPECT_NEAR(top.lo.x, front.lo.x, 0.01);
    EXPECT_NEAR(top.hi.x, front.hi.x, 0.01);
    EXPECT_NEAR(right.lo.y, front.lo.y, 0.01);
    EXPECT_NEAR(right.hi.y, front.hi.y, 0.01);
    if (std::string(angle) == "first") {
      EXPECT_GT(top.lo.y, front.hi.y) << "first angle: the top view below the front";
      EXPECT_LT(right.hi.x, front.lo.x) << "and the right view to its left";
      EXPECT_LT(iso.hi.x, front.lo.x);
      EXPECT_GT(iso.lo.y, front.hi.y);
    } else {
      EXPECT_LT(top.hi.y, front.lo.y) << "third angle: the top view above the front";
      EXPECT_GT(right.lo.x, front.hi.x) << "and the right view to its right";
      EXPECT_GT(iso.lo.x, front.hi.x);
      EXPECT_LT(iso.hi.y, front.lo.y);
    }
  }
  const auto bad = run_inkline("render '" + box + "' --sheet --view top -o bad.svg", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("'--sheet' draws the front, top, right and iso views"), std::string::npos) << bad.output;
  const auto anim = run_inkline("render '" + box + "' --sheet --frames 1-3 --turntable 10 -o bad-####.svg", dir);
  EXPECT_EQ(anim.code, 2);
  EXPECT_NE(anim.output.find("cannot be animated"), std::string::npos) << anim.output;
  EXPECT_FALSE(fs::exists(dir + "/bad.svg"));
  EXPECT_FALSE(fs::exists(dir + "/bad-0001.svg"));
}

TEST(print, a_scene_of_two_meshes_has_layers_per_mesh_and_kind) {
  const std::string dir = fresh_dir("print-meshes");
  write_cube(dir, 1.0);
  std::ofstream(dir + "/two.xml") << "<inkline version=\"1\">\n<mesh file=\"cube.off\"/>\n"
                                     "<mesh file=\"cube.off\"><translate v=\"0.5,0.5,1.5\"/></mesh>\n"
                                     "<lines hidden=\"true\"/>\n</inkline>\n";
  const auto r = run_inkline("render two.xml -o two.svg", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir + "/two.svg").c_str()));
  std::vector<std::string> labels;
  for (pugi::xml_node g : doc.child("svg").children("g")) labels.push_back(g.attribute("inkscape:label").value());
  EXPECT_EQ(labels, (std::vector<std::string>{"mesh 1 hidden", "mesh 2 hidden", "mesh 1 crease", "mesh 2 crease",
                                              "mesh 1 silhouette", "mesh 2 silhouette"}))
      << r.output;
}

TEST(print, a_plotted_sheet_has_a_layer_per_pen) {
  const std::string dir = fresh_dir("print-sheet-plot");
  const std::string box = write_cube(dir, 1.0, 2.0, 3.0);
  const auto r = run_inkline("render '" + box + "' --sheet --page A4 --plotter -o s.svg --stats s.json", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir + "/s.svg").c_str()));
  std::vector<std::string> ids;
  for (pugi::xml_node g : doc.child("svg").children("g")) ids.push_back(g.attribute("id").value());
  EXPECT_EQ(ids, (std::vector<std::string>{"pen-1"})) << "one pen draws every view";
  EXPECT_NE(inkline::test::slurp(dir + "/s.json").find("\"plot\""), std::string::npos);
}
