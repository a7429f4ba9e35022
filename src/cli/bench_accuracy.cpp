// inkline bench-accuracy: the speed / accuracy trade of docs/accuracy.md, measured. For each
// mesh and size, the ID-image pipeline at several id-scales against the exact mode: median
// frame time and precision / recall / Hausdorff of the visible segments against exact.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/bench_accuracy.h"
#include "cli/options.h"
#include "core/errors.h"
#include "core/limits.h"
#include "core/temp_file.h"
#include "export/accuracy_plot.h"
#include "export/svg_diff.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "raster/scene_renderers.h"
#include "scene/parse_text.h"
#include "scene/scene.h"

namespace inkline {

const char* const kBenchAccuracyHelp = R"(Usage: inkline bench-accuracy [options]

Renders each mesh (fitted, the default camera: eye 2.5,-2.5,1.8, fov 35) with the exact
visibility and with the ID image at each id-scale; prints a Markdown table of the median
frame time (the whole render_frame: detect, ID image or exact visibility, visible segments,
linking and the plain strokes), the median of the visibility stages alone (ID image +
visible segments, or exact visibility), and precision / recall / F1 / Hausdorff of the
visible segments against the exact mode at 0.5 px and 1 px.
  --meshes A,B,..   sample meshes (default triceratops,fandisk,armadillo,elephant)
  --sizes N,M       square output sizes in px (default 512,2048)
  --scales K,..     id-scales (default 0.5,1,2,4)
  --reps N          frames timed per setting, median reported (default 5)
  --out FILE.md     write the table there too
  --plot FILE.png   draw time against F1 at 1 px
)";

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ',')) v.push_back(part);
  return v;
}

std::vector<std::vector<glm::dvec2>> lines_of(const std::vector<Segment>& segs) {
  std::vector<std::vector<glm::dvec2>> out;
  out.reserve(segs.size());
  for (const Segment& s : segs) out.push_back({s.a, s.b});
  return out;
}

struct Row {
  std::string mesh, mode;
  int size = 0;
  double scale = 0, ms = 0;
  double vis_ms = 0;  // median of the ID image + visibility stages alone
  size_t segments = 0;
  DiffResult d05, d1;
};

}  // namespace

int bench_accuracy_command(int argc, char** argv) {
  std::vector<std::string> meshes = {"triceratops", "fandisk", "armadillo", "elephant"};
  std::vector<int> sizes = {512, 2048};
  std::vector<double> scales = {0.5, 1, 2, 4};
  int reps = 5;
  std::string out_path, plot_path;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError("option " + quote(a) + ": needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kBenchAccuracyHelp;
      return 0;
    } else if (a == "--meshes") meshes = split(value());
    else if (a == "--sizes") {
      sizes.clear();
      for (auto& s : split(value())) {
        const double v = parse_number(a, s);
        if (v < 1 || v > limits::kMaxImageSidePx || v != std::floor(v))
          throw InputError("option '--sizes': whole numbers from 1 to " + std::to_string(limits::kMaxImageSidePx));
        sizes.push_back(int(v));
      }
    } else if (a == "--scales") {
      scales.clear();
      for (auto& s : split(value())) {
        const double v = parse_number(a, s);
        if (!(v > 0 && v <= limits::kMaxIdScale))
          throw InputError("option '--scales': each greater than 0 and at most " + format_number(limits::kMaxIdScale));
        scales.push_back(v);
      }
    } else if (a == "--reps") reps = std::max(1, int(parse_number(a, value())));
    else if (a == "--out") out_path = value();
    else if (a == "--plot") plot_path = value();
    else throw InputError("unknown option " + quote(a) + " (see inkline bench-accuracy --help)");
  }

  std::vector<Row> rows;
  for (const std::string& name : meshes) {
    const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/" + name + ".off";
    if (!std::filesystem::exists(file)) {
      std::cerr << "inkline: " << file << ": missing, skipped (run samples/fetch-meshes.sh)\n";
      continue;
    }
    for (int size : sizes) {
      Scene s;
      s.source = file;
      s.meshes.push_back(fitted_mesh(file));
      s.camera_given = true;
      s.camera.width = s.camera.height = size;
      const PreparedScene scene = prepare_scene(s);
      RendererNeeds needs;  // the ID image (the exact runs draw without it)
      needs.id_image = true;
      SceneRenderers renderers(scene.geometry, needs);
      auto run = [&](const FrameOptions& opt, double& median_ms, double& median_vis) {
        std::vector<double> ms, vis;
        FrameResult r;
        for (int k = 0; k < reps; ++k) {
          Timer t;
          r = render_frame(scene.geometry, scene.camera, opt, renderers);
          ms.push_back(t.ms());
          vis.push_back(std::max(0.0, r.stats.get_ms("id_image", 0)) + r.stats.get_ms("visibility", 0));
        }
        std::sort(ms.begin(), ms.end());
        median_ms = ms[ms.size() / 2];
        std::sort(vis.begin(), vis.end());
        median_vis = vis[vis.size() / 2];
        return r.segments;
      };
      FrameOptions exact_opt;
      exact_opt.visibility_mode = VisibilityMode::Exact;
      Row ex{name, "exact", size, 0, 0, 0, 0, {}, {}};
      const std::vector<Segment> ref = run(exact_opt, ex.ms, ex.vis_ms);
      const auto ref_lines = lines_of(ref);
      ex.segments = ref.size();
      ex.d05 = diff_polylines(ref_lines, ref_lines, {0.5});
      ex.d1 = diff_polylines(ref_lines, ref_lines, {1.0});
      rows.push_back(ex);
      for (double k : scales) {
        FrameOptions opt;
        opt.id_scale = k;
        Row r{name, "id", size, k, 0, 0, 0, {}, {}};
        std::vector<Segment> segs;
        try {
          segs = run(opt, r.ms, r.vis_ms);
        } catch (const InputError& e) {  // e.g. the ID image exceeds the GL size limit
          std::cerr << "inkline: " << name << " " << size << " id-scale " << k << ": " << e.what() << '\n';
          continue;
        }
        const auto lines = lines_of(segs);
        r.segments = segs.size();
        r.d05 = diff_polylines(lines, ref_lines, {0.5});
        r.d1 = diff_polylines(lines, ref_lines, {1.0});
        rows.push_back(r);
      }
      std::cerr << "inkline: " << name << " " << size << " done\n";
    }
  }

  // The table: precision = share of the ID-image segments within tol of exact; recall =
  // share of the exact segments within tol of the ID-image ones.
  std::ostringstream md;
  md << "| mesh | size | mode | frame ms | visibility ms | segments | P@0.5 | R@0.5 | F1@0.5 | P@1 | R@1 | F1@1 | Hausdorff px |\n"
     << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char buf[512];
  for (const Row& r : rows) {
    const std::string mode = r.mode == "exact" ? "exact" : "id ×" + ([&] {
      char b[16];
      std::snprintf(b, sizeof b, "%g", r.scale);
      return std::string(b);
    })();
    std::snprintf(buf, sizeof buf,
                  "| %s | %d² | %s | %.1f | %.1f | %zu | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f |\n",
                  r.mesh.c_str(), r.size, mode.c_str(), r.ms, r.vis_ms, r.segments, r.d05.precision,
                  r.d05.recall, r.d05.f1, r.d1.precision, r.d1.recall, r.d1.f1, r.d1.hausdorff);
    md << buf;
  }
  std::cout << md.str();
  if (!out_path.empty()) write_text_file(out_path, md.str());

  if (!plot_path.empty()) {
    std::vector<PlotSeries> series;
    int color = 0;
    for (const std::string& name : meshes) {
      for (size_t si = 0; si < sizes.size(); ++si) {
        PlotSeries s;
        s.name = name + " " + std::to_string(sizes[si]) + "²";
        s.dashed = si > 0;
        s.color = color;
        for (const Row& r : rows)
          if (r.mesh == name && r.size == sizes[si] && r.mode == "id") {
            char b[16];
            std::snprintf(b, sizeof b, "×%g", r.scale);
            s.points.push_back({r.ms, r.d1.f1, b});
          }
        PlotSeries ex;  // the exact mode: a marker of its own, not joined to the curve
        ex.color = color;
        for (const Row& r : rows)
          if (r.mesh == name && r.size == sizes[si] && r.mode == "exact")
            ex.points.push_back({r.ms, 1.0, "exact " + std::to_string(sizes[si])});
        if (!s.points.empty()) series.push_back(s);
        if (!ex.points.empty()) series.push_back(ex);
      }
      ++color;
    }
    double y_min = 1.0;
    for (const auto& s : series)
      for (const auto& p : s.points) y_min = std::min(y_min, p.y);
    y_min = std::max(0.0, std::floor(y_min * 20.0) / 20.0);
    if (y_min >= 1.0) y_min = 0.95;
    write_accuracy_plot(plot_path, series, "ID-image visibility against exact: time vs F1 at 1 px",
                        "median frame time [ms, log scale]", "F1 at 1 px vs exact", y_min);
  }
  return 0;
}

}  // namespace inkline
