#include "raster/cpu_id_rasterizer.h"

#include <algorithm>
#include <atomic>
#include <string>
#include <functional>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "core/errors.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "core/tolerances.h"
#include "raster/cpu_primitives.h"

namespace inkline {
namespace {

// The primitives touching each band: items[start[b] .. start[b + 1]), in drawing order.
template <class Primitive>
struct Bins {
  std::vector<uint32_t> start, fill;
  std::vector<const Primitive*> items;
};

// Bins the primitives of every list, the lists in order (the order they are drawn in).
template <class Primitive>
void bin(const std::vector<std::vector<Primitive>>& lists, int band_rows, int n_bands, Bins<Primitive>& bins) {
  bins.start.assign(size_t(n_bands) + 1, 0u);
  for (const std::vector<Primitive>& prims : lists)
    for (const Primitive& p : prims)
      for (int b = p.row0 / band_rows; b <= p.row1 / band_rows; ++b) ++bins.start[size_t(b) + 1];
  for (size_t b = 0; b < size_t(n_bands); ++b) bins.start[b + 1] += bins.start[b];
  bins.items.resize(bins.start.back());
  bins.fill.assign(bins.start.begin(), bins.start.end() - 1);
  for (const std::vector<Primitive>& prims : lists)
    for (const Primitive& p : prims)
      for (int b = p.row0 / band_rows; b <= p.row1 / band_rows; ++b) bins.items[bins.fill[size_t(b)]++] = &p;
}

// Runs chunk(c) for c in [0, n_chunks) on up to n_threads threads, each taking the next chunk
// left, so a thread that starts late (a loaded machine) finds less to do instead of being
// waited for.
void run_chunks(int n_threads, size_t n_chunks, const std::function<void(size_t)>& chunk) {
  Chunks c;
  c.items = c.count = n_chunks;
  inkline::run_chunks(c, n_threads, chunk);
}

constexpr size_t kSetupChunk = 4096;  // vertices or faces a thread sets up at a time

// Each face's closed component, or empty when the geometry is not closed: every side of
// every face is one edge's, each edge has a face on both sides, and those run it opposite
// ways (a surface consistently oriented). Faces meeting at edges are one component.
std::vector<uint32_t> closed_components(const MeshGeometry& g) {
  const size_t n = g.faces.size();
  if (n == 0 || 2 * g.edges.size() != 3 * n) return {};
  auto runs = [&](uint32_t f, uint32_t a, uint32_t b) {  // whether face f's boundary runs a -> b
    const glm::uvec3& c = g.faces[f];
    return (c[0] == a && c[1] == b) || (c[1] == a && c[2] == b) || (c[2] == a && c[0] == b);
  };
  std::vector<uint32_t> parent(n);
  for (uint32_t f = 0; f < n; ++f) parent[f] = f;
  auto root = [&](uint32_t f) {
    while (parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  };
  for (const MeshEdge& e : g.edges) {
    if (e.f0 >= n || e.f1 >= n || !runs(e.f0, e.v0, e.v1) || !runs(e.f1, e.v1, e.v0)) return {};
    const uint32_t a = root(e.f0), b = root(e.f1);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  for (uint32_t f = 0; f < n; ++f) parent[f] = root(f);
  return parent;  // a component is named by its lowest face
}

// Whether every closed component encloses a positive volume with its corners in order
// (counter-clockwise seen from outside: its front faces are the ones seen from outside).
bool outward(const std::vector<uint32_t>& component, const std::vector<glm::dvec3>& positions,
             const std::vector<glm::uvec3>& faces) {
  if (component.empty()) return false;
  std::vector<double> volume(faces.size(), 0.0);  // six times it, by the component's lowest face
  for (size_t f = 0; f < faces.size(); ++f) {
    const glm::uvec3& c = faces[f];
    volume[component[f]] += glm::dot(positions[c[0]], glm::cross(positions[c[1]], positions[c[2]]));
  }
  for (size_t f = 0; f < faces.size(); ++f)
    if (component[f] == f && !(volume[f] > 0.0)) return false;
  return true;
}

std::vector<glm::dvec3> positions_relative_to(const MeshGeometry& g, glm::dvec3 origin) {
  std::vector<glm::dvec3> out;
  out.reserve(g.positions.size());
  for (const glm::dvec3& p : g.positions) out.push_back(p - origin);
  return out;
}

}  // namespace

struct CpuIdRasterizer::Impl {
  glm::dvec3 origin{0.0};             // positions are kept relative to this point (precision)
  std::vector<glm::dvec3> positions;  // relative to origin
  std::vector<glm::uvec3> faces;
  std::vector<glm::uvec2> edge_vertices;  // v0, v1 of each MeshGeometry edge
  std::vector<uint32_t> component;  // each face's closed component (empty: not closed)
  bool closed_outward = false;      // closed, and every component faces out (outward())
  int threads = 0;             // 0: the process's thread count (core/parallel.h)
  bool threads_given = false;  // else only for large images
  // Scratch, kept between frames.
  std::vector<cpu_raster::Vertex> vertices;
  std::vector<std::vector<cpu_raster::Triangle>> triangles;  // set up per chunk of faces, in order
  std::vector<cpu_raster::Triangle> fan;                     // one face's (one band)
  std::vector<std::vector<cpu_raster::Line>> lines;          // (one list)
  Bins<cpu_raster::Triangle> triangle_bins;
  Bins<cpu_raster::Line> line_bins;
  std::vector<std::vector<float>> depth;  // one band's depth buffer per thread (one band: the image's)
};

CpuIdRasterizer::CpuIdRasterizer(const MeshGeometry& g, int threads) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.origin = (g.bbox_min + g.bbox_max) * 0.5;
  m.positions = positions_relative_to(g, m.origin);
  m.faces = g.faces;
  m.edge_vertices.reserve(g.edges.size());
  for (const MeshEdge& e : g.edges) m.edge_vertices.emplace_back(e.v0, e.v1);
  m.threads = threads;
  m.threads_given = threads > 0;
  m.component = closed_components(g);
  m.closed_outward = outward(m.component, m.positions, m.faces);
}

CpuIdRasterizer::~CpuIdRasterizer() = default;

void CpuIdRasterizer::move_to(const MeshGeometry& g) {
  Impl& m = *impl_;
  if (g.n_faces() != m.faces.size() || g.n_edges() != m.edge_vertices.size() ||
      g.positions.size() != m.positions.size())
    throw InternalError("inkline: the ID rasterizer was moved to other geometry");
  m.positions = positions_relative_to(g, m.origin);
  m.closed_outward = outward(m.component, m.positions, m.faces);
}

IdImage CpuIdRasterizer::render(const Camera& cam, const std::vector<FeatureEdge>& features,
                                double id_scale) {
  Impl& m = *impl_;
  IdImage img = empty_id_image(cam, id_scale, m.faces.size());
  const int limit = limits::kMaxCpuIdImageSidePx;
  if (img.width > limit || img.height > limit)
    throw InputError("ID image of " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                     " px exceeds the CPU rasterizer's limit of " + std::to_string(limit) +
                     " px a side: lower --id-scale or --size");
  check_id_count(m.faces.size(), features.size());
  const int W = img.width, H = img.height;

  // One thread draws a small image whole (one band), each face as it is set up; otherwise
  // the image is drawn in bands of rows, each thread a band at a time.
  const bool large = double(W) * double(H) > double(kThreadedMinPixels);
  const int threads_wanted = m.threads_given ? m.threads : large ? thread_count() : 1;
  const bool one_band = threads_wanted <= 1 && double(W) * double(H) <= double(kOneBandMaxPixels);
  const int band_rows = std::clamp(kBandPixels / W, 1, H);
  const int n_bands = (H + band_rows - 1) / band_rows;
  const int n_threads = std::clamp(threads_wanted, 1, n_bands);

  // Setup: every vertex to clip space (and window, when inside) once, then the faces clipped
  // and set up, each thread a run of faces into its own list (one band: as they are drawn).
  const glm::dmat4 mvp = cam.view_projection() * glm::translate(glm::dmat4(1.0), m.origin);
  m.vertices.resize(m.positions.size());
  run_chunks(n_threads, (m.positions.size() + kSetupChunk - 1) / kSetupChunk, [&](size_t c) {
    const size_t v0 = c * kSetupChunk, v1 = std::min(m.positions.size(), v0 + kSetupChunk);
    for (size_t v = v0; v < v1; ++v)
      m.vertices[v] = cpu_raster::make_vertex(mvp * glm::dvec4(m.positions[v], 1.0), W, H);
  });
  // Back faces are left out where no ray can see one first: the surfaces are closed and face
  // out, and the near plane cuts none of them (every vertex in front of it), so a ray meets a
  // front face where it enters a surface before any back face where it leaves (docs/
  // performance.md, "Back faces").
  bool near_cuts = false;
  for (const cpu_raster::Vertex& v : m.vertices) near_cuts = near_cuts || (v.outside & cpu_raster::kNearPlaneBit);
  const bool cull_back = m.closed_outward && !near_cuts;
  auto setup_face = [&](size_t f, std::vector<cpu_raster::Triangle>& out) {
    const glm::uvec3& c = m.faces[f];
    cpu_raster::setup_triangle(m.vertices[c[0]], m.vertices[c[1]], m.vertices[c[2]], uint32_t(f + 1), W, H,
                               tol::kFaceOffsetFactor, tol::kFaceOffsetUnits, out, cull_back);
  };
  auto setup_lines = [&] {
    m.lines.resize(1);
    m.lines[0].clear();
    for (size_t k = 0; k < features.size(); ++k) {
      if (features[k].edge >= m.edge_vertices.size())
        throw InternalError("inkline: a feature edge is not an edge of the ID rasterizer's geometry");
      const glm::uvec2 e = m.edge_vertices[features[k].edge];
      cpu_raster::setup_line(m.vertices[e.x].clip, m.vertices[e.y].clip, img.n_faces + 1u + uint32_t(k), W, H,
                             m.lines[0]);
    }
  };
  // Marks in `shown` the features that own a pixel of ids [begin, end).
  const uint32_t first_feature = img.n_faces + 1, n_features = uint32_t(features.size());
  // Most pixels are faces or background, so a block of them is first tested whole (a test
  // the compiler vectorizes) and only a block holding a feature is read pixel by pixel.
  auto mark_shown = [&](const uint32_t* begin, const uint32_t* end, uint8_t* shown) {
    constexpr ptrdiff_t kBlock = 64;
    auto is_feature = [&](uint32_t id) { return id - first_feature < n_features; };  // (faces, 0 wrap)
    auto mark = [&](const uint32_t* from, const uint32_t* to) {
      for (const uint32_t* id = from; id != to; ++id)
        if (is_feature(*id)) shown[*id - first_feature] = 1;
    };
    const uint32_t* id = begin;
    for (; end - id >= kBlock; id += kBlock) {
      uint32_t any = 0;
      for (ptrdiff_t k = 0; k < kBlock; ++k) any |= uint32_t(is_feature(id[k]));
      if (any) mark(id, id + kBlock);
    }
    mark(id, end);
  };

  if (one_band) {  // each face set up and drawn at once: no list of set-up triangles kept
    const size_t n = size_t(W) * size_t(H);
    img.ids.assign(n, IdImage::kBackground);
    m.depth.resize(std::max<size_t>(m.depth.size(), 1));
    m.depth[0].assign(n, 1.0f);
    float* depth = m.depth[0].data();
    const cpu_raster::Band band{W, 0, H, img.ids.data(), depth};
    for (size_t f = 0; f < m.faces.size(); ++f) {
      m.fan.clear();
      setup_face(f, m.fan);
      for (const cpu_raster::Triangle& tri : m.fan) cpu_raster::draw_triangle(tri, band);
    }
    setup_lines();
    for (const cpu_raster::Line& line : m.lines[0]) cpu_raster::draw_line(line, band);
    img.feature_shown.assign(features.size(), 0);
    if (!m.lines[0].empty()) mark_shown(img.ids.data(), img.ids.data() + n, img.feature_shown.data());
    return img;
  }

  const size_t face_chunks = (m.faces.size() + kSetupChunk - 1) / kSetupChunk;
  m.triangles.resize(face_chunks);
  run_chunks(n_threads, face_chunks, [&](size_t c) {
    std::vector<cpu_raster::Triangle>& out = m.triangles[c];
    out.clear();
    const size_t f0 = c * kSetupChunk, f1 = std::min(m.faces.size(), f0 + kSetupChunk);
    for (size_t f = f0; f < f1; ++f) setup_face(f, out);
  });
  setup_lines();
  bin(m.triangles, band_rows, n_bands, m.triangle_bins);
  bin(m.lines, band_rows, n_bands, m.line_bins);
  img.ids.assign(size_t(W) * size_t(H), IdImage::kBackground);

  if (m.depth.size() < size_t(n_threads)) m.depth.resize(size_t(n_threads));
  for (int t = 0; t < n_threads; ++t) m.depth[size_t(t)].resize(size_t(band_rows) * size_t(W));
  // Each thread marks the features its bands show while their pixels are in its cache.
  std::vector<std::vector<uint8_t>> shown(size_t(n_threads), std::vector<uint8_t>(features.size(), 0));
  std::atomic<int> next_band{0};
  run_chunks(n_threads, size_t(n_threads), [&](size_t thread) {  // whole bands, each alone: any order gives the same image
    float* depth = m.depth[size_t(thread)].data();
    uint8_t* mark = shown[size_t(thread)].data();
    for (int b; (b = next_band.fetch_add(1)) < n_bands;) {
      cpu_raster::Band band;
      band.width = W;
      band.row0 = b * band_rows;
      band.row1 = std::min(H, band.row0 + band_rows);
      band.ids = img.ids.data() + size_t(band.row0) * size_t(W);
      band.depth = depth;
      std::fill(depth, depth + size_t(band.row1 - band.row0) * size_t(W), 1.0f);
      for (uint32_t i = m.triangle_bins.start[size_t(b)]; i < m.triangle_bins.start[size_t(b) + 1]; ++i)
        cpu_raster::draw_triangle(*m.triangle_bins.items[i], band);
      for (uint32_t i = m.line_bins.start[size_t(b)]; i < m.line_bins.start[size_t(b) + 1]; ++i)
        cpu_raster::draw_line(*m.line_bins.items[i], band);
      if (m.line_bins.start[size_t(b)] == m.line_bins.start[size_t(b) + 1]) continue;  // no line here
      mark_shown(band.ids, band.ids + size_t(band.row1 - band.row0) * size_t(W), mark);
    }
  });
  img.feature_shown = std::move(shown[0]);
  for (size_t t = 1; t < shown.size(); ++t)
    for (size_t k = 0; k < features.size(); ++k) img.feature_shown[k] |= shown[t][k];
  return img;
}

}  // namespace inkline
