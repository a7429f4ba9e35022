#include "visibility/visible_segments.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"
#include "core/tolerances.h"
#include "geom/clip.h"
#include "geom/pixel_walk.h"

namespace inkline {
namespace {

// Less work than this to a chunk is not worth a thread.
constexpr size_t kMinPixelsPerBand = size_t(1) << 18;
constexpr size_t kMinEdgesPerChunk = 128;

// The features of img with at least one pixel: bands of the image on the threads, each
// marking its own copy; the copies are joined.
std::vector<uint8_t> features_in(const IdImage& img, size_t n_features) {
  const Chunks bands = split_work(img.ids.size(), kMinPixelsPerBand);
  std::vector<std::vector<uint8_t>> band_L(bands.count, std::vector<uint8_t>(n_features, 0));
  run_chunks(bands, [&](size_t band) {
    // (Locals: a byte store may alias anything, so members would be read again per pixel.)
    uint8_t* mark = band_L[band].data();
    const uint32_t first = img.n_faces + 1, n = uint32_t(n_features);
    const uint32_t* id = img.ids.data() + bands.begin(band);
    const uint32_t* const end = img.ids.data() + bands.end(band);
    for (; id != end; ++id)
      if (*id - first < n) mark[*id - first] = 1;  // (unsigned: a face or 0 wraps past n)
  });
  std::vector<uint8_t> in_L = std::move(band_L[0]);
  for (size_t b = 1; b < bands.count; ++b)
    for (size_t k = 0; k < in_L.size(); ++k) in_L[k] |= band_L[b][k];
  return in_L;
}

}  // namespace

VisibleSegments visible_segments(const IdImage& img, const MeshGeometry& g, const Camera& cam,
                                 const std::vector<FeatureEdge>& features,
                                 const VisibilityOptions& opt) {
  // Build L: the feature edges that contributed at least one pixel, as the rasterizer found
  // them while drawing, or else by scanning the image.
  const bool marked = img.feature_shown.size() == features.size();
  const std::vector<uint8_t> scanned = marked ? std::vector<uint8_t>() : features_in(img, features.size());
  const std::vector<uint8_t>& in_L = marked ? img.feature_shown : scanned;

  const glm::dmat4 vp = cam.view_projection();
  const double W = img.width, H = img.height;  // [ID px]
  const double R = opt.probe_px;
  // Each edge of L is scanned on its own: chunks of them on the threads, joined in order.
  const Chunks chunks = split_work(features.size(), kMinEdgesPerChunk);
  std::vector<VisibleSegments> chunk_out(chunks.count);
  run_chunks(chunks, [&](size_t chunk) {
    VisibleSegments& out = chunk_out[chunk];
    std::vector<uint32_t> neighbours, met, before;  // per segment, this sample, last hidden one
    for (size_t k = chunks.begin(chunk); k < chunks.end(chunk); ++k) {
      if (!in_L[k]) continue;
      ++out.edges_in_L;
      const uint32_t own_id = img.n_faces + 1 + uint32_t(k);
      const MeshEdge& e = g.edges[features[k].edge];
      const glm::dvec4 c0 = vp * glm::dvec4(g.positions[e.v0], 1.0);
      const glm::dvec4 c1 = vp * glm::dvec4(g.positions[e.v1], 1.0);

      // Clip the edge to the near and far planes and to the eye's front (geom::clip_edge).
      const std::optional<geom::ClippedEdge> clipped = geom::clip_edge(c0, c1, W, H);
      if (!clipped) continue;
      const geom::ClippedEdge& ce = *clipped;
      const double t0 = ce.t0, t1 = ce.t1;
      const glm::dvec3 p0 = ce.p0, p1 = ce.p1;

      // Restrict the scan to the image, widened by the probe radius.
      double s0 = 0.0, s1 = 1.0;
      const glm::dvec2 a(p0), b(p1);
      if (!geom::clip_box(a, b, glm::dvec2(-R - 1), glm::dvec2(W + R + 1, H + R + 1), s0, s1))
        continue;

      // Screen parameter s -> edge parameter t (perspective-correct) and NDC depth.
      auto edge_t = [&](double s) { return ce.edge_t(s); };
      auto depth = [&](double s) { return p0.z + (p1.z - p0.z) * s; };

      const glm::dvec2 d = b - a;
      const double len = glm::length(d) * (s1 - s0);
      const glm::dvec2 nrm = glm::length(d) > 0.0 ? glm::dvec2(-d.y, d.x) / glm::length(d)
                                                 : glm::dvec2(0.0);
      const int n = std::max(1, int(std::ceil(len / tol::kScanStepPx)));
      const double ds = (s1 - s0) / n;
      const double slack = len > 0.0 ? tol::kLineEndSlackPx / len * (s1 - s0) : 0.0;  // in s

      // Scan: at each sample, look at the point and along the perpendicular; `found` gets the
      // other feature edges seen there.
      auto shows_up = [&](double s, std::vector<uint32_t>& found) {
        const glm::dvec2 p = a + d * s;
        bool seen = false;
        found.clear();
        // Every pixel the probe crosses: a line at 45° is 1/sqrt(2) px thick across its
        // direction, and one ending at a pixel corner shows a sliver, which point samples
        // along the probe step over.
        geom::walk_pixels(p - nrm * R, p + nrm * R, [&](int x, int y) {
          const uint32_t id = img.at(x, y);
          if (id == own_id) seen = true;
          else if (img.is_feature(id)) found.push_back(features[img.feature_index(id)].edge);
        });
        return seen;
      };

      // Record each run of visible samples as a segment. Its neighbours are the edges met on
      // its samples and on the hidden samples just before and after it (where an adjacent
      // edge took the shared pixel).
      int run_start = -1;
      neighbours.clear();
      before.clear();
      for (int i = 0; i <= n + 1; ++i) {
        const bool vis = i <= n && shows_up(s0 + ds * i, met);
        if (i <= n && (vis || run_start >= 0))
          neighbours.insert(neighbours.end(), met.begin(), met.end());
        if (vis && run_start < 0) {
          run_start = i;
          neighbours.insert(neighbours.end(), before.begin(), before.end());
        }
        if (!vis) before = met;
        if (vis || run_start < 0) continue;
        const int i0 = run_start, i1 = i - 1;
        run_start = -1;
        // Ends: on the edge's end (or clip point) when the run reaches it, or stops within
        // the rasterization slack of the edge's true end; else half a step beyond the run.
        const bool reaches_start = i0 == 0 || (t0 == 0.0 && s0 == 0.0 && ds * i0 <= slack);
        const bool reaches_end = i1 == n || (t1 == 1.0 && s1 == 1.0 && ds * (n - i1) <= slack);
        const double sa = reaches_start ? s0 : s0 + ds * (i0 - 0.5);
        const double sb = reaches_end ? s1 : s0 + ds * (i1 + 0.5);
        Segment seg;
        seg.a = (a + d * sa) / glm::dvec2(img.scale_x, img.scale_y);
        seg.b = (a + d * sb) / glm::dvec2(img.scale_x, img.scale_y);
        seg.za = depth(sa);
        seg.zb = depth(sb);
        seg.ta = edge_t(sa);
        seg.tb = edge_t(sb);
        seg.edge = features[k].edge;
        seg.kind = features[k].kind;
        std::sort(neighbours.begin(), neighbours.end());
        neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
        seg.neighbours = neighbours;
        neighbours.clear();
        out.segments.push_back(std::move(seg));
      }
    }
  });
  VisibleSegments out;
  for (VisibleSegments& c : chunk_out) {
    out.edges_in_L += c.edges_in_L;
    out.segments.insert(out.segments.end(), std::make_move_iterator(c.segments.begin()),
                        std::make_move_iterator(c.segments.end()));
  }
  return out;
}

}  // namespace inkline
