#include "particles/phase.h"

#include <cmath>

namespace inkline::phase {

double norm(double h, double P) {
  const double n = h - std::floor(h / P) * P;
  return n >= P || n < 0.0 ? 0.0 : n;  // h just below a multiple of P can round up to P
}

double diff(double h0, double h1, double P) {
  const double d = norm(h1 - h0, P);
  return d < P / 2.0 ? d : d - P;
}

double avg(double h0, double w0, double h1, double w1, double P) {
  const double w = w0 + w1;
  if (!(w > 0.0)) return norm(h0, P);
  return norm(h0 + diff(h0, h1, P) * (w1 / w), P);
}

double avg(const std::vector<Weighted>& phases, double P) {
  if (phases.empty()) return 0.0;
  double h = norm(phases[0].h, P), w = phases[0].w;
  for (size_t i = 1; i < phases.size(); ++i) {
    h = avg(h, w, phases[i].h, phases[i].w, P);
    w += phases[i].w;
  }
  return h;
}

double pdist(double h0, double h1, double d, double P) { return d + diff(norm(h0 + d, P), h1, P); }

}  // namespace inkline::phase
