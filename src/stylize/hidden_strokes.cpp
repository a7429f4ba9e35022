#include "stylize/hidden_strokes.h"

#include <algorithm>
#include <cmath>

#include "core/limits.h"
#include "core/math.h"
#include "core/tolerances.h"

namespace inkline {

std::vector<double> fitted_dashes(const std::vector<glm::dvec2>& points, bool closed, double dash,
                                  double gap) {
  const size_t n = points.size();
  // A period below limits::kMinDashPeriodPx (a hairline pen) would write a dash array as long
  // as the path in half px: drawn solid.
  if (n < 2 || !(dash > 0.0) || !(gap > 0.0) || !(dash + gap >= limits::kMinDashPeriodPx)) return {};
  const size_t pieces = closed && n > 2 ? n : n - 1;
  // The lengths of the stretches between corners.
  std::vector<double> runs;
  double run = 0.0, total = 0.0;
  for (size_t i = 0; i < pieces; ++i) {
    const glm::dvec2 d = points[(i + 1) % n] - points[i];
    const double len = glm::length(d);
    if (!(len > 0.0)) continue;
    if (run > 0.0 && i > 0) {  // a corner at points[i]?
      glm::dvec2 before(0.0);
      for (size_t k = i; k-- > 0 && before == glm::dvec2(0.0);) before = points[k + 1] - points[k];
      if (before != glm::dvec2(0.0) && angle_between_deg(before, d) > tol::kHiddenDashCornerDeg) {
        runs.push_back(run);
        run = 0.0;
      }
    }
    run += len;
    total += len;
  }
  if (run > 0.0) runs.push_back(run);

  std::vector<double> out;  // on, off, on, …
  bool dashed = false;
  auto on = [&](double l) {
    if (out.size() % 2 == 1) out.back() += l;  // joins the dash before it (a corner)
    else out.push_back(l);
  };
  for (const double L : runs) {
    const double period = dash + gap;
    const double gaps = std::max(1.0, std::round((L - dash) / period));
    const double stretch = L / ((gaps + 1.0) * dash + gaps * gap);
    if (!(stretch <= tol::kHiddenDashMaxStretch && stretch >= 1.0 / tol::kHiddenDashMaxStretch)) {
      on(L);  // too short for a gap: solid
      continue;
    }
    dashed = true;
    on(dash * stretch);
    for (int k = 0; k < int(gaps); ++k) {
      out.push_back(gap * stretch);
      out.push_back(dash * stretch);
    }
  }
  if (!dashed) return {};
  out.push_back(std::max(total, gap));  // never reached: the array does not repeat
  return out;
}

std::vector<Stroke> hidden_strokes(const std::vector<Path>& paths, const StyleOptions& styles) {
  std::vector<Stroke> out;
  out.reserve(paths.size());
  for (const Path& p : paths) {
    if (p.points.size() < 2) continue;
    const Style& s = styles.hidden_for(p.mesh);
    Stroke st;
    st.points = p.points;
    st.closed = p.closed && p.points.size() > 2;
    st.paint = Paint::Stroke;
    st.width = s.width_px;
    st.color = s.color;
    st.kind = p.kind;
    st.mesh = p.mesh;
    const HiddenDash d = hidden_dash(s, s.width_px);
    st.dash = fitted_dashes(st.points, st.closed, d.dash_px, d.gap_px);
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace inkline
