// libOSMesa (and the LLVM it pulls in) is loaded only by a process that draws an OpenGL image
// (src/raster/gl_api.h): read from outside, through the dynamic loader's own report
// (LD_DEBUG=files names every library it maps, at start and by dlopen).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/cli.h"
#include "support/scenes.h"

namespace fs = std::filesystem;

namespace {

const std::string kTriceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";

// Whether `inkline ARGS`, run in dir, succeeded and mapped libOSMesa.
bool loads_osmesa(const std::string& args, const std::string& dir) {
  const inkline::test::CommandRun r = inkline::test::run_shell(
      "cd '" + dir + "' && LD_DEBUG=files '" INKLINE_BINARY "' " + args + " 2>&1");
  EXPECT_EQ(r.code, 0) << args << "\n" << r.output.substr(0, 2000);
  return r.output.find("libOSMesa") != std::string::npos;
}

}  // namespace

TEST(gl_loading, commands_that_draw_no_opengl_image_never_load_osmesa) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run ./setup.sh build";
  const std::string dir = inkline::test::fresh_dir("gl-loading");
  EXPECT_FALSE(loads_osmesa("--help", dir));
  EXPECT_FALSE(loads_osmesa("render --help", dir));
  EXPECT_FALSE(loads_osmesa("render '" + kTriceratops + "' --fit -q -o still.svg", dir))
      << "the default ID image is drawn by the CPU rasterizer";
  EXPECT_FALSE(loads_osmesa("render '" + kTriceratops + "' --fit --visibility exact -q -o exact.svg", dir));
  EXPECT_FALSE(loads_osmesa("diff exact.svg exact.svg", dir));
}

TEST(gl_loading, hatching_or_the_gl_id_image_loads_it_when_drawn) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run ./setup.sh build";
  const std::string dir = inkline::test::fresh_dir("gl-loading-needed");
  EXPECT_TRUE(loads_osmesa("render '" + kTriceratops + "' --fit --id-raster gl -q -o gl.svg", dir));
  EXPECT_TRUE(loads_osmesa("render '" + kTriceratops + "' --fit --visibility exact --hatch -q -o hatched.svg", dir));
}
