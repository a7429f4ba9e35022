#include "scene/wave_surface.h"

#include <cmath>
#include <cstdint>

#include "core/math.h"
#include "core/random.h"
#include "scene/parse_text.h"

namespace inkline {

std::vector<Wave> wave_set(const WaveOptions& o) {
  const double theta = radians(o.direction_deg);
  const double k0 = 2.0 * kPi / o.wavelength;
  const double omega0 = 2.0 * kPi / o.period_s;
  const double g = omega0 * omega0 / k0;  // the gravity that gives the main wave its period [world units / s²]
  auto wave = [&](double angle, double ratio, double amplitude, double phase) {
    Wave w;
    w.direction = {std::cos(angle), std::sin(angle)};
    w.k = k0 / ratio;
    w.omega = std::sqrt(g * w.k);
    w.amplitude = amplitude;
    w.phase = phase;
    return w;
  };
  std::vector<Wave> out{wave(theta, 1.0, o.amplitude, 0.0)};
  SplitMix64 rng(uint64_t(o.seed));
  for (int i = 1; i < o.waves; ++i) {  // three numbers each, in this order
    const double ratio = kWaveShortest + (kWaveLongest - kWaveShortest) * rng.uniform01();
    const double off = radians(o.spread_deg) * rng.uniform_pm1();
    const double phase = 2.0 * kPi * rng.uniform01();
    out.push_back(wave(theta + off, ratio, o.amplitude * ratio * ratio * std::abs(std::cos(off)), phase));
  }
  return out;
}

double wave_height_bound(const WaveOptions& o) {
  double sum = 0.0;
  for (const Wave& w : wave_set(o)) sum += std::abs(w.amplitude);
  return sum;
}

std::vector<glm::dvec3> wave_positions(const WaveOptions& o, double t_s) {
  const size_t n = size_t(o.cells) + 1;
  std::vector<double> xy(n);  // make_plane's coordinates, one per column (and row)
  for (size_t i = 0; i < n; ++i) xy[i] = o.size * (double(i) / o.cells - 0.5);
  std::vector<glm::dvec3> p(n * n);
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < n; ++i) p[j * n + i] = {xy[i], xy[j], 0.0};
  // Wave w at column i, row j: A·cos(a_i + b_j) with a_i = k·dx·x_i and
  // b_j = k·dy·y_j − ω·t + phase, as A·cos b_j · cos a_i − A·sin b_j · sin a_i.
  std::vector<double> ca(n), sa(n);
  for (const Wave& w : wave_set(o)) {
    for (size_t i = 0; i < n; ++i) {
      const double a = w.k * w.direction.x * xy[i];
      ca[i] = std::cos(a), sa[i] = std::sin(a);
    }
    for (size_t j = 0; j < n; ++j) {
      const double b = w.k * w.direction.y * xy[j] - w.omega * t_s + w.phase;
      const double cb = w.amplitude * std::cos(b), sb = w.amplitude * std::sin(b);
      glm::dvec3* row = &p[j * n];
      for (size_t i = 0; i < n; ++i) row[i].z += cb * ca[i] - sb * sa[i];
    }
  }
  return p;
}

std::string wave_problem(const WaveOptions& o) {
  const double cell = o.size / o.cells;  // [world units]
  const double shortest = kWaveMinCells / kWaveShortest * cell;
  if (o.wavelength < shortest)
    return "must be at least " + format_number(kWaveMinCells / kWaveShortest) + " cells (" +
           format_number(shortest) + " world units at size " + format_number(o.size) + " and " +
           std::to_string(o.cells) + " cells), got " + format_number(o.wavelength) +
           ": the grid cannot show the shorter waves; give more cells or a longer wavelength";
  return "";
}

}  // namespace inkline
