// inkline bench-accuracy: the speed / accuracy trade of docs/accuracy.md, measured. For each
// mesh and size, the ID-image pipeline at several id-scales against the exact mode: median
// frame time, precision / recall / Hausdorff of the visible segments against exact, and the
// same of the drawn paths against the exact mode's drawn paths.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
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
visible segments against the exact mode at 0.5 px and 1 px; then a second table of what
is drawn: the path count and precision / recall / F1 of the linked paths against the exact
mode's linked paths at 0.05, 0.25, 0.5 and 1 px (for the exact rows: its paths against its
own visible segments, what linking costs the exact mode).
  --meshes A,B,..   sample meshes (default triceratops,fandisk,armadillo,elephant)
  --sizes N,M       square output sizes in px (default 512,2048)
  --scales K,..     id-scales (default 0.5,1,2,4)
  --reps N          frames timed per setting, median reported (default 5)
  --id-raster R     what draws the ID images: cpu (default, as inkline render) or gl
  --out FILE.md     write the table there too
  --plot FILE.png   draw time against the segments' F1 at 1 px
  --plot-drawn FILE.png
                    draw time against the drawn paths' F1 at 0.25 px
)";

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ',')) v.push_back(part);
  return v;
}

using Lines = std::vector<std::vector<glm::dvec2>>;

Lines lines_of(const std::vector<Segment>& segs) {
  Lines out;
  out.reserve(segs.size());
  for (const Segment& s : segs) out.push_back({s.a, s.b});
  return out;
}

// The drawn paths' match distances [px].
constexpr double kDrawnTolPx[] = {0.05, 0.25, 0.5, 1.0};
constexpr size_t kDrawnPlotTol = 1;  // the plot's: 0.25 px

struct Row {
  std::string mesh, mode;
  int size = 0;
  double scale = 0, ms = 0;
  double vis_ms = 0;  // median of the ID image + visibility stages alone
  size_t segments = 0, paths = 0;
  DiffResult d05, d1;  // visible segments against the exact mode's
  DiffResult drawn[std::size(kDrawnTolPx)];  // drawn paths against the exact mode's (exact: its segments)
};

std::string mode_name(const Row& r) {
  if (r.mode == "exact") return "exact";
  char b[24];
  std::snprintf(b, sizeof b, "id ×%g", r.scale);
  return b;
}

// Time against F1 (of the segments at 1 px, or of the drawn paths at 0.25 px) per mesh and size.
void write_plot(const std::string& path, const std::vector<Row>& rows, const std::vector<std::string>& meshes,
                const std::vector<int>& sizes, bool drawn) {
  auto f1 = [&](const Row& r) { return drawn ? r.drawn[kDrawnPlotTol].f1 : r.d1.f1; };
  std::vector<PlotSeries> series;
  int color = 0;
  for (const std::string& name : meshes) {
    for (size_t si = 0; si < sizes.size(); ++si) {
      PlotSeries s;
      s.name = name + " " + std::to_string(sizes[si]) + "²";
      s.dashed = si > 0;
      s.color = color;
      PlotSeries ex;  // the exact mode: a marker of its own, not joined to the curve
      ex.color = color;
      for (const Row& r : rows) {
        if (r.mesh != name || r.size != sizes[si]) continue;
        if (r.mode == "id") s.points.push_back({r.ms, f1(r), mode_name(r).substr(3)});
        else ex.points.push_back({r.ms, drawn ? f1(r) : 1.0, "exact " + std::to_string(sizes[si])});
      }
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
  if (drawn)
    write_accuracy_plot(path, series, "Drawn paths against the exact mode's: time vs F1 at 0.25 px",
                        "median frame time [ms, log scale]", "F1 at 0.25 px vs exact paths", y_min);
  else
    write_accuracy_plot(path, series, "ID-image visibility against exact: time vs F1 at 1 px",
                        "median frame time [ms, log scale]", "F1 at 1 px vs exact", y_min);
}

}  // namespace

int bench_accuracy_command(int argc, char** argv) {
  std::vector<std::string> meshes = {"triceratops", "fandisk", "armadillo", "elephant"};
  std::vector<int> sizes = {512, 2048};
  std::vector<double> scales = {0.5, 1, 2, 4};
  int reps = 5;
  IdRaster id_raster = VisibilityOptions{}.id_raster;  // render's default
  std::string out_path, plot_path, plot_drawn_path;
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
    else if (a == "--id-raster") {
      const std::string r = value();
      if (r != "gl" && r != "cpu") throw InputError("option '--id-raster': gl or cpu, got " + quote(r));
      id_raster = r == "cpu" ? IdRaster::Cpu : IdRaster::Gl;
    }
    else if (a == "--out") out_path = value();
    else if (a == "--plot") plot_path = value();
    else if (a == "--plot-drawn") plot_drawn_path = value();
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
      needs.id_raster = id_raster;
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
        return r;
      };
      FrameOptions exact_opt;
      exact_opt.visibility_mode = VisibilityMode::Exact;
      Row ex;
      ex.mesh = name, ex.mode = "exact", ex.size = size;
      const FrameResult exact = run(exact_opt, ex.ms, ex.vis_ms);
      const Lines ref_lines = lines_of(exact.segments), ref_paths = path_polylines(exact.paths);
      ex.segments = exact.segments.size();
      ex.paths = exact.paths.size();
      ex.d05 = diff_polylines(ref_lines, ref_lines, {0.5});
      ex.d1 = diff_polylines(ref_lines, ref_lines, {1.0});
      for (size_t t = 0; t < std::size(kDrawnTolPx); ++t)
        ex.drawn[t] = diff_polylines(ref_paths, ref_lines, {kDrawnTolPx[t]});
      rows.push_back(ex);
      for (double k : scales) {
        FrameOptions opt;
        opt.id_scale = k;
        opt.visibility.id_raster = id_raster;
        Row r;
        r.mesh = name, r.mode = "id", r.size = size, r.scale = k;
        FrameResult id;
        try {
          id = run(opt, r.ms, r.vis_ms);
        } catch (const InputError& e) {  // e.g. the ID image exceeds the GL size limit
          std::cerr << "inkline: " << name << " " << size << " id-scale " << k << ": " << e.what() << '\n';
          continue;
        }
        const Lines lines = lines_of(id.segments), paths = path_polylines(id.paths);
        r.segments = id.segments.size();
        r.paths = id.paths.size();
        r.d05 = diff_polylines(lines, ref_lines, {0.5});
        r.d1 = diff_polylines(lines, ref_lines, {1.0});
        for (size_t t = 0; t < std::size(kDrawnTolPx); ++t)
          r.drawn[t] = diff_polylines(paths, ref_paths, {kDrawnTolPx[t]});
        rows.push_back(r);
      }
      std::cerr << "inkline: " << name << " " << size << " done\n";
    }
  }

  // The tables: precision = share of the ID-image segments (paths) within tol of exact;
  // recall = share of the exact segments (paths) within tol of the ID-image ones.
  std::ostringstream md;
  md << "| mesh | size | mode | frame ms | visibility ms | segments | P@0.5 | R@0.5 | F1@0.5 | P@1 | R@1 | F1@1 | Hausdorff px |\n"
     << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char buf[512];
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "| %s | %d² | %s | %.1f | %.1f | %zu | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f |\n",
                  r.mesh.c_str(), r.size, mode_name(r).c_str(), r.ms, r.vis_ms, r.segments, r.d05.precision,
                  r.d05.recall, r.d05.f1, r.d1.precision, r.d1.recall, r.d1.f1, r.d1.hausdorff);
    md << buf;
  }
  md << "\nDrawn paths (exact rows: against their own segments; id rows: against the exact mode's paths):\n\n"
     << "| mesh | size | mode | paths |";
  for (double t : kDrawnTolPx) md << " P@" << t << " | R@" << t << " | F1@" << t << " |";
  md << "\n|---|---|---|---:|";
  for (size_t t = 0; t < std::size(kDrawnTolPx); ++t) md << "---:|---:|---:|";
  md << "\n";
  for (const Row& r : rows) {
    md << "| " << r.mesh << " | " << r.size << "² | " << mode_name(r) << " | " << r.paths << " |";
    for (const DiffResult& d : r.drawn) {
      std::snprintf(buf, sizeof buf, " %.4f | %.4f | %.4f |", d.precision, d.recall, d.f1);
      md << buf;
    }
    md << "\n";
  }
  std::cout << md.str();
  if (!out_path.empty()) write_text_file(out_path, md.str());
  if (!plot_path.empty()) write_plot(plot_path, rows, meshes, sizes, false);
  if (!plot_drawn_path.empty()) write_plot(plot_drawn_path, rows, meshes, sizes, true);
  return 0;
}

}  // namespace inkline
