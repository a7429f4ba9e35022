// Tests for load_scene: a full scene read into the struct, the samples, and one bad scene
// per kind of error (the message must name the file, the line and the attribute).
#include "scene/load_scene.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/limits.h"

namespace inkline {
namespace {

namespace fs = std::filesystem;

/// Writes text to a new file "scene.xml" in a fresh folder; returns its path.
std::string write_scene(const std::string& text, const std::string& name = "scene.xml") {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::path(testing::TempDir()) /
                       ("inkline-load-scene-" + std::to_string(::getpid()) + "-" +
                        std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// The message of the InputError that load_scene throws ("" if it does not throw).
std::string scene_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << "component " << i;
}

TEST(load_scene, full_scene_round_trips) {
  const std::string path = write_scene(R"(<?xml version="1.0"?>
<!-- every element once -->
<inkline version="1">
  <mesh file="meshes/a.off" fit="true">
    <scale v="2"/>
    <translate v="0, 0, 0.5"/>
  </mesh>
  <mesh file="/abs/b.obj">
    <matrix v="1 0 0 3
               0 1 0 4
               0 0 1 5
               0 0 0 1"/>
  </mesh>
  <camera eye="1,2,3" target="0,0,1" up="0,0,1" fov="40" near="0.1" far="100"/>
  <light direction="0,0,1"/>
  <lines kinds="silhouette, crease" crease-angle="45" detect="random" detect-fraction="0.1"/>
  <output size="640x480" id-scale="2" name="out/x" formats="svg,png">
    <file pattern="frames/f-####.pdf"/>
  </output>
</inkline>
)");
  const Scene s = load_scene(path);
  EXPECT_EQ(s.source, path);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].file, (fs::path(path).parent_path() / "meshes/a.off").string());
  EXPECT_TRUE(s.meshes[0].fit);
  // Listed order is application order: scale by 2, then move up by 0.5.
  const glm::dvec4 p = s.meshes[0].transform * glm::dvec4(1.0, 0.0, 1.0, 1.0);
  expect_near(glm::dvec3(p), {2.0, 0.0, 2.5});
  EXPECT_EQ(s.meshes[1].file, "/abs/b.obj");
  EXPECT_FALSE(s.meshes[1].fit);
  const glm::dvec4 q = s.meshes[1].transform * glm::dvec4(0.0, 0.0, 0.0, 1.0);
  expect_near(glm::dvec3(q), {3.0, 4.0, 5.0});  // row-major: translation in the last column

  EXPECT_TRUE(s.camera_given);
  EXPECT_FALSE(s.camera.orthographic);
  expect_near(s.camera.eye, {1, 2, 3});
  expect_near(s.camera.target, {0, 0, 1});
  expect_near(s.camera.up, {0, 0, 1});
  EXPECT_DOUBLE_EQ(s.camera.fovy_deg, 40.0);
  EXPECT_DOUBLE_EQ(s.camera.near_plane, 0.1);
  EXPECT_DOUBLE_EQ(s.camera.far_plane, 100.0);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.height, 480);
  expect_near(s.frame.light_dir, {0, 0, 1});
  EXPECT_EQ(s.frame.detect.kinds, EdgeKind::Silhouette | EdgeKind::Crease);
  EXPECT_DOUBLE_EQ(s.frame.detect.crease_angle_deg, 45.0);
  EXPECT_EQ(s.frame.detect.method, DetectMethod::Random);
  EXPECT_DOUBLE_EQ(s.frame.detect.random_fraction, 0.1);
  EXPECT_DOUBLE_EQ(s.frame.id_scale, 2.0);
  EXPECT_EQ(s.output.patterns(),
            (std::vector<std::string>{"out/x.svg", "out/x.png", "frames/f-####.pdf"}));
}

TEST(load_scene, rotate_is_right_handed_in_degrees) {
  const Scene s = load_scene(write_scene(
      R"(<inkline><mesh file="m.off"><rotate axis="0,0,2" deg="90"/></mesh></inkline>)"));
  expect_near(glm::dvec3(s.meshes[0].transform * glm::dvec4(1, 0, 0, 1)), {0, 1, 0});
}

TEST(load_scene, defaults_without_optional_elements) {
  const Scene s = load_scene(write_scene(R"(<inkline><mesh file="m.off"/></inkline>)"));
  const Scene d;
  EXPECT_FALSE(s.camera_given);
  EXPECT_FALSE(s.meshes[0].fit);
  EXPECT_EQ(s.meshes[0].transform, glm::dmat4(1.0));
  EXPECT_EQ(s.camera.width, d.camera.width);
  EXPECT_EQ(s.camera.height, d.camera.height);
  EXPECT_EQ(s.frame.detect.kinds, EdgeKind::All);
  EXPECT_DOUBLE_EQ(s.frame.detect.crease_angle_deg, d.frame.detect.crease_angle_deg);
  EXPECT_EQ(s.frame.detect.method, DetectMethod::Brute);
  EXPECT_DOUBLE_EQ(s.frame.id_scale, 1.0);
  EXPECT_TRUE(s.output.patterns().empty());
  expect_near(s.frame.light_dir, d.frame.light_dir);
}

TEST(load_scene, orthographic_camera) {
  const Scene s = load_scene(write_scene(R"(<inkline><mesh file="m.off"/>
    <camera projection="orthographic" height="3" eye="0,0,5" target="0,0,0" up="0,1,0"/>
    <output name="o" /></inkline>)"));
  EXPECT_TRUE(s.camera.orthographic);
  EXPECT_DOUBLE_EQ(s.camera.ortho_height, 3.0);
  EXPECT_EQ(s.output.patterns(), std::vector<std::string>{"o.svg"});  // svg by default
}

TEST(load_scene, is_scene_file_by_extension) {
  EXPECT_TRUE(is_scene_file("a/b.xml"));
  EXPECT_TRUE(is_scene_file("B.SCENE"));
  EXPECT_FALSE(is_scene_file("a.off"));
  EXPECT_FALSE(is_scene_file("xml"));
}

/// Every sample scene reads, its meshes exist once fetched, and it names its outputs.
TEST(load_scene, samples_load) {
  const fs::path samples = fs::path(INKLINE_SOURCE_DIR) / "samples";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(samples)) {
    if (entry.path().extension() != ".xml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene s = load_scene(entry.path().string());
    ++count;
    ASSERT_FALSE(s.meshes.empty());
    EXPECT_TRUE(s.camera_given);
    EXPECT_FALSE(s.output.patterns().empty());
    if (fs::exists(samples / "meshes") && s.meshes[0].procedural.empty()) {
      EXPECT_TRUE(fs::exists(s.meshes[0].file)) << s.meshes[0].file;
    }
  }
  EXPECT_GE(count, 6);
}

TEST(load_scene, triceratops_sample_is_the_default_scene) {
  const Scene s = load_scene((fs::path(INKLINE_SOURCE_DIR) / "samples/triceratops.xml").string());
  expect_near(s.camera.eye, {1.6, 0.8, 1.6});  // the mesh is Y-up: standing, front right
  expect_near(s.camera.target, {0, 0, 0});
  expect_near(s.camera.up, {0, 1, 0});
  EXPECT_DOUBLE_EQ(s.camera.fovy_deg, 35.0);
  EXPECT_EQ(s.camera.width, 512);
  EXPECT_EQ(s.camera.height, 512);
  EXPECT_TRUE(s.meshes.at(0).fit);
  EXPECT_EQ(s.output.patterns(),
            (std::vector<std::string>{"inkline-out/triceratops.svg", "inkline-out/triceratops.pdf",
                                      "inkline-out/triceratops.png"}));
}

// ---------------------------------------------------------------------------------------
// Errors: each case is a scene, the line the message must give, and words it must contain
// (usually "attribute 'NAME'").

struct BadScene {
  const char* name;
  const char* body;  // placed on line 3, after "<inkline>\n<mesh file=\"m.off\"/>\n"
  int line;
  const char* expect;
};

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.name; }

class BadSceneTest : public testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, names_file_line_and_attribute) {
  const BadScene& c = GetParam();
  const std::string path =
      write_scene(std::string("<inkline>\n<mesh file=\"m.off\"/>\n") + c.body + "\n</inkline>\n");
  const std::string msg = scene_error(path);
  ASSERT_FALSE(msg.empty()) << "no InputError for " << c.body;
  EXPECT_EQ(msg.rfind(path + ":" + std::to_string(c.line) + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  std::cout << "    " << msg.substr(msg.rfind('/') + 1) << '\n';  // the messages, for review
}

INSTANTIATE_TEST_SUITE_P(
    load_scene, BadSceneTest,
    testing::Values(
        BadScene{"unknown_element", "<lamp/>", 3, "<lamp>: unknown element in <inkline>"},
        BadScene{"dash_period_too_short", "<style name=\"d\" preset=\"dashed\" dash-period=\"0.01\"/>", 3,
                 "attribute 'dash-period' of <style>: must be 0 or at least 0.5 px, got 0.01"},
        BadScene{"elasticity_one", "<animation elasticity=\"1\"/>", 3, "attribute 'elasticity' of <animation>"},
        BadScene{"unknown_attribute", "<camera eye=\"1,1,1\" zoom=\"2\"/>", 3,
                 "unknown attribute 'zoom'"},
        BadScene{"missing_mesh_file", "<mesh fit=\"true\"/>", 3,
                 "missing required attribute 'file'"},
        BadScene{"fov_too_large", "<camera fov=\"180\"/>", 3, "attribute 'fov' of <camera>"},
        BadScene{"fov_zero", "<camera fov=\"0\"/>", 3, "attribute 'fov' of <camera>"},
        BadScene{"fov_nan", "<camera fov=\"nan\"/>", 3, "attribute 'fov' of <camera>: 'nan'"},
        BadScene{"fov_text", "<camera\n  fov=\"abc\"/>", 3, "attribute 'fov'"},
        BadScene{"eye_inf", "<camera eye=\"1,inf,1\"/>", 3, "attribute 'eye'"},
        BadScene{"eye_two_components", "<camera eye=\"1,1\"/>", 3,
                 "attribute 'eye' of <camera>: expected 3 numbers"},
        BadScene{"eye_empty_component", "<camera eye=\"1,,1\"/>", 3, "attribute 'eye'"},
        BadScene{"eye_equals_target", "<camera eye=\"1,2,3\" target=\"1,2,3\"/>", 3,
                 "attribute 'target'"},
        BadScene{"zero_up", "<camera up=\"0,0,0\"/>", 3, "attribute 'up'"},
        BadScene{"up_parallel_to_view", "<camera eye=\"0,0,5\" target=\"0,0,0\" up=\"0,0,1\"/>",
                 3, "attribute 'up'"},
        BadScene{"eye_and_target_overflow", "<camera eye=\"1e308,-1e308,1e308\" target=\"-1e308,1e308,-1e308\"/>",
                 3, "<camera>: the eye and the target are too far apart"},
        BadScene{"fov_denormal", "<camera fov=\"1e-320\"/>", 3, "attribute 'fov' of <camera>: must be at least 0.001"},
        BadScene{"duplicate_attribute", "<camera fov=\"20\" fov=\"40\"/>", 3, "attribute 'fov' is given twice"},
        BadScene{"nul_reference", "<style name=\"a&#0;b\"/>", 3, "a character reference to NUL (&#0;)"},
        BadScene{"nul_reference_hex", "<style name=\"a&#x000;b\"/>", 3, "(&#x000;)"},
        BadScene{"multi_line_text", "<camera/>\nsome\ntext\n", 3, "unexpected text 'some\\ntext'"},
        BadScene{"long_text", "<camera/>0123456789012345678901234567890123456789-and-more", 3,
                 "unexpected text '012345678901234567890123...'"},
        BadScene{"near_after_far", "<camera near=\"5\" far=\"1\"/>", 3, "attribute 'far'"},
        BadScene{"fov_on_orthographic", "<camera projection=\"orthographic\" fov=\"30\"/>", 3,
                 "attribute 'fov'"},
        BadScene{"bad_projection", "<camera projection=\"fisheye\"/>", 3,
                 "attribute 'projection'"},
        BadScene{"two_cameras", "<camera/>\n<camera/>", 4, "<camera>: given twice (first at line 3)"},
        BadScene{"zero_light", "<light direction=\"0,0,0\"/>", 3, "attribute 'direction'"},
        BadScene{"size_not_wxh", "<output size=\"512\"/>", 3, "attribute 'size' of <output>"},
        BadScene{"size_zero", "<output size=\"0x512\"/>", 3, "attribute 'size'"},
        BadScene{"size_too_big", "<output size=\"65537x10\"/>", 3, "attribute 'size'"},
        BadScene{"size_negative", "<output size=\"-5x10\"/>", 3, "attribute 'size'"},
        BadScene{"id_scale_zero", "<output id-scale=\"0\"/>", 3, "attribute 'id-scale'"},
        BadScene{"id_scale_negative", "<output id-scale=\"-1\"/>", 3, "attribute 'id-scale'"},
        BadScene{"bad_format", "<output name=\"x\" formats=\"svg,gif\"/>", 3,
                 "attribute 'formats'"},
        BadScene{"bad_pattern_extension", "<output>\n  <file pattern=\"x.jpg\"/>\n</output>", 4,
                 "attribute 'pattern' of <file>"},
        BadScene{"crease_angle_above_180", "<lines crease-angle=\"181\"/>", 3,
                 "attribute 'crease-angle' of <lines>"},
        BadScene{"crease_angle_negative", "<lines crease-angle=\"-1\"/>", 3,
                 "attribute 'crease-angle'"},
        BadScene{"bad_kind", "<lines kinds=\"silhouette,outline\"/>", 3, "attribute 'kinds'"},
        BadScene{"bad_fit", "<mesh file=\"m.off\" fit=\"yes\"/>", 3, "attribute 'fit'"},
        BadScene{"bad_procedural", "<mesh procedural=\"sea\"/>", 3,
                 "attribute 'procedural' of <mesh>: expected one of 'wave', got 'sea'"},
        BadScene{"file_and_procedural", "<mesh file=\"m.off\" procedural=\"wave\"/>", 3,
                 "attribute 'procedural' of <mesh>: a mesh is either a file or procedural"},
        BadScene{"wave_attribute_on_a_file", "<mesh file=\"m.off\" cells=\"8\"/>", 3,
                 "<mesh>: unknown attribute 'cells'"},
        BadScene{"wave_cells_too_many", "<mesh procedural=\"wave\" cells=\"5000\"/>", 3,
                 "attribute 'cells' of <mesh>: must be from 1 to 1024, got 5000"},
        BadScene{"wave_cells_fraction", "<mesh procedural=\"wave\" cells=\"9.5\"/>", 3,
                 "attribute 'cells' of <mesh>: must be a whole number, got 9.5"},
        BadScene{"wave_cells_zero", "<mesh procedural=\"wave\" cells=\"0\"/>", 3, "attribute 'cells' of <mesh>"},
        BadScene{"wave_amplitude_nan", "<mesh procedural=\"wave\" amplitude=\"nan\"/>", 3,
                 "attribute 'amplitude' of <mesh>: 'nan' is not a finite number"},
        BadScene{"wave_amplitude_negative", "<mesh procedural=\"wave\" amplitude=\"-0.1\"/>", 3,
                 "attribute 'amplitude' of <mesh>: must be from 0 to"},
        BadScene{"wave_size_zero", "<mesh procedural=\"wave\" size=\"0\"/>", 3, "attribute 'size' of <mesh>"},
        BadScene{"wave_period_zero", "<mesh procedural=\"wave\" period=\"0\"/>", 3,
                 "attribute 'period' of <mesh>: must be greater than 0"},
        BadScene{"wave_too_many_waves", "<mesh procedural=\"wave\" waves=\"17\"/>", 3,
                 "attribute 'waves' of <mesh>: must be from 1 to 16, got 17"},
        BadScene{"wave_spread_beyond_90", "<mesh procedural=\"wave\" spread=\"120\"/>", 3,
                 "attribute 'spread' of <mesh>"},
        BadScene{"wavelength_too_short_for_the_grid",
                 "<mesh procedural=\"wave\" size=\"2\" cells=\"20\" wavelength=\"0.3\"/>", 3,
                 "attribute 'wavelength' of <mesh>: must be at least 5 cells (0.5 world units at size 2 "
                 "and 20 cells), got 0.3"},
        BadScene{"zero_scale", "<mesh file=\"m.off\">\n<scale v=\"1,0,1\"/></mesh>", 4,
                 "attribute 'v' of <scale>"},
        BadScene{"mirror", "<mesh file=\"m.off\">\n<scale v=\"-1,1,1\"/></mesh>", 3,
                 "<mesh>: its transform mirrors"},
        BadScene{"rotate_zero_axis", "<mesh file=\"m.off\"><rotate axis=\"0,0,0\" deg=\"5\"/></mesh>",
                 3, "attribute 'axis' of <rotate>"},
        BadScene{"matrix_15_numbers",
                 "<mesh file=\"m.off\"><matrix v=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0\"/></mesh>", 3,
                 "attribute 'v' of <matrix>: expected 16 numbers"},
        BadScene{"matrix_projective",
                 "<mesh file=\"m.off\"><matrix v=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1\"/></mesh>", 3,
                 "attribute 'v' of <matrix>: the last row"},
        BadScene{"child_in_leaf", "<light direction=\"1,1,1\">\n<camera/></light>", 4,
                 "<camera>: unknown element in <light>"},
        BadScene{"text_in_element", "<lines>\nthick</lines>", 3, "unexpected text 'thick'"},
        BadScene{"malformed_xml", "<camera fov=\"30\">", 4, "malformed XML: Start-end tags mismatch"}),
    [](const auto& info) { return std::string(info.param.name); });

// <mesh procedural="wave">: no file, its attributes read into SceneMesh::wave (the rest keep
// their defaults), transforms and styles as for any mesh.
TEST(load_scene, a_procedural_wave_mesh) {
  const std::string path = write_scene(R"(<inkline>
  <mesh procedural="wave" size="3" cells="40" amplitude="0.05" wavelength="0.7" direction="60"
        waves="5" spread="20" period="2" seed="7" style="ink">
    <translate v="0,0,0.5"/>
  </mesh>
  <mesh procedural="wave"/>
</inkline>
)");
  const Scene s = load_scene(path);
  ASSERT_EQ(s.meshes.size(), 2u);
  const SceneMesh& m = s.meshes[0];
  EXPECT_EQ(m.procedural, "wave");
  EXPECT_EQ(m.file, "");
  EXPECT_EQ(m.wave.size, 3.0);
  EXPECT_EQ(m.wave.cells, 40);
  EXPECT_EQ(m.wave.amplitude, 0.05);
  EXPECT_EQ(m.wave.wavelength, 0.7);
  EXPECT_EQ(m.wave.direction_deg, 60.0);
  EXPECT_EQ(m.wave.waves, 5);
  EXPECT_EQ(m.wave.spread_deg, 20.0);
  EXPECT_EQ(m.wave.period_s, 2.0);
  EXPECT_EQ(m.wave.seed, 7);
  EXPECT_EQ(m.style.all, "ink");
  EXPECT_NEAR(m.transform[3][2], 0.5, 1e-12);
  const WaveOptions defaults;
  EXPECT_EQ(s.meshes[1].wave.cells, defaults.cells);
  EXPECT_EQ(s.meshes[1].wave.amplitude, defaults.amplitude);
}

TEST(load_scene, structural_errors) {
  const std::string no_mesh = write_scene("<inkline>\n<camera/>\n</inkline>\n");
  EXPECT_NE(scene_error(no_mesh).find("no <mesh>"), std::string::npos) << scene_error(no_mesh);

  const std::string wrong_root = write_scene("<scene>\n</scene>\n");
  EXPECT_NE(scene_error(wrong_root).find(wrong_root + ":1: "), std::string::npos);
  EXPECT_NE(scene_error(wrong_root).find("<inkline>"), std::string::npos);

  const std::string version = write_scene("<inkline version=\"2\"><mesh file=\"m.off\"/></inkline>");
  EXPECT_NE(scene_error(version).find("attribute 'version'"), std::string::npos);

  const std::string missing = (fs::path(write_scene("")).parent_path() / "nowhere.xml").string();
  EXPECT_NE(scene_error(missing).find(missing + ": no such file"), std::string::npos);

  const std::string empty = write_scene("");
  EXPECT_NE(scene_error(empty).find(empty), std::string::npos);
}

TEST(load_scene, crlf_line_numbers) {
  const std::string path =
      write_scene("<inkline>\r\n<mesh file=\"m.off\"/>\r\n\r\n<camera fov=\"500\"/>\r\n</inkline>\r\n");
  EXPECT_NE(scene_error(path).find(path + ":4: "), std::string::npos) << scene_error(path);
}

TEST(load_scene, hatch_element) {
  const Scene s = load_scene(write_scene(R"(<inkline><mesh file="m.off"/>
<hatch enabled="true" density="2.5" min-length="6" steps="7" tolerance="12" wiggle="0.5"/>
</inkline>)"));
  const HatchOptions& h = s.frame.hatch;
  EXPECT_TRUE(h.enabled);
  EXPECT_EQ(h.density, 2.5);
  EXPECT_EQ(h.min_length_px, 6.0);
  EXPECT_EQ(h.steps, 7);
  EXPECT_EQ(h.tolerance, 12.0);
  EXPECT_EQ(h.wiggle_px, 0.5);
  // Absent attributes: HatchOptions' defaults.
  const Scene d = load_scene(write_scene(R"(<inkline><mesh file="m.off"/><hatch/></inkline>)"));
  const HatchOptions defaults;
  EXPECT_FALSE(d.frame.hatch.enabled);
  EXPECT_EQ(d.frame.hatch.density, defaults.density);
  EXPECT_EQ(d.frame.hatch.min_length_px, defaults.min_length_px);
  EXPECT_EQ(d.frame.hatch.steps, defaults.steps);
  EXPECT_EQ(d.frame.hatch.tolerance, defaults.tolerance);
  EXPECT_EQ(d.frame.hatch.wiggle_px, defaults.wiggle_px);
  // Bad values name the attribute and the element.
  for (const auto& [xml, what] : std::vector<std::pair<std::string, std::string>>{
           {R"(<hatch density="0"/>)", "attribute 'density' of <hatch>"},
           {R"(<hatch steps="2.5"/>)", "attribute 'steps' of <hatch>"},
           {R"(<hatch steps="0"/>)", "attribute 'steps' of <hatch>"},
           {R"(<hatch tolerance="300"/>)", "attribute 'tolerance' of <hatch>"},
           {R"(<hatch enabled="yes"/>)", "attribute 'enabled' of <hatch>"},
           {R"(<hatch colour="red"/>)", "colour"}}) {
    const std::string path = write_scene("<inkline><mesh file=\"m.off\"/>" + xml + "</inkline>");
    EXPECT_NE(scene_error(path).find(what), std::string::npos) << xml << ": " << scene_error(path);
  }
}


// A scene file is read only when it is a regular file within limits::kMaxSceneFileBytes
// holding at most limits::kMaxSceneElements elements; below that, reading it takes time
// linear in its size (40 000 transforms: well under a second, once quadratic).
TEST(load_scene, bounded_files_and_linear_time) {
  const std::string dir = fs::path(write_scene("")).parent_path().string();
  const std::string fifo = dir + "/fifo.xml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(scene_error(fifo).find("not a regular file"), std::string::npos) << scene_error(fifo);
  EXPECT_NE(scene_error(dir).find("not a regular file"), std::string::npos);

  const std::string sparse = dir + "/sparse.xml";
  std::ofstream(sparse) << "<inkline>";
  fs::resize_file(sparse, limits::kMaxSceneFileBytes + 1);
  EXPECT_NE(scene_error(sparse).find("more than the limit of 16 MiB"), std::string::npos) << scene_error(sparse);

  std::string many = "<inkline>\n";
  for (size_t i = 0; i <= limits::kMaxSceneElements; ++i) many += "<a/>";
  EXPECT_NE(scene_error(write_scene(many + "</inkline>\n")).find("more than 1000000 elements"), std::string::npos);

  // Entities are not expanded: a "billion laughs" stays a few bytes.
  std::string bomb = "<?xml version=\"1.0\"?>\n<!DOCTYPE inkline [\n<!ENTITY a0 \"ha\">\n";
  for (int i = 1; i < 10; ++i) {
    bomb += "<!ENTITY a" + std::to_string(i) + " \"";
    for (int k = 0; k < 10; ++k) bomb += "&a" + std::to_string(i - 1) + ";";
    bomb += "\">\n";
  }
  const Scene laughs = load_scene(write_scene(bomb + "]>\n<inkline>\n<mesh file=\"m.off\"/>\n<style name=\"&a9;\"/>\n</inkline>\n"));
  ASSERT_EQ(laughs.styles.size(), 1u);
  EXPECT_EQ(laughs.styles.begin()->first, "&a9;");

  std::string transforms = "<inkline>\n<mesh file=\"m.off\">\n";
  for (int i = 0; i < 40000; ++i) transforms += "  <translate v=\"0,0,0.00001\"/>\n";
  const auto t0 = std::chrono::steady_clock::now();
  const Scene s = load_scene(write_scene(transforms + "</mesh>\n</inkline>\n"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NEAR(s.meshes.at(0).transform[3][2], 0.4, 1e-9);
  EXPECT_LT(seconds, 5.0) << "a generous bound; quadratic parsing took minutes under ASan";
}

}  // namespace
}  // namespace inkline
