#pragma once
// The wave surface of <mesh procedural="wave"> (options/wave_options.h): its waves, and its
// vertices at a time t. Plain (glm and std): the sequence driver re-makes the vertices every
// frame without OpenMesh; make_wave (scene/procedural_mesh.h) builds the mesh from them.
//
// The vertex order is make_plane's (row by row from −y, each row from −x) whatever t is, and
// the faces are make_plane's too, so a wave surface keeps its topology and its face indices
// from frame to frame: only the heights change. A height field has no fold, so every face
// stays non-degenerate and faces +z at every t.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "options/wave_options.h"

namespace inkline {

/// One directional wave: height = amplitude · cos(k · dot(direction, (x, y)) − ω · t + phase).
struct Wave {
  glm::dvec2 direction{1.0, 0.0};  // unit, in the xy plane: where the crests travel
  double k = 1.0;                  // wave number, 2π / wavelength [rad / world unit]
  double omega = 1.0;              // angular frequency [rad / s]
  double amplitude = 0.0;          // [world units]
  double phase = 0.0;              // [rad]
};

/// The shortest of the other waves, as a fraction of the main wavelength, and the longest.
constexpr double kWaveShortest = 0.4, kWaveLongest = 0.9;  // [1]
/// Grid cells the shortest wave must span at least (2: a wave shorter than two cells cannot
/// be told from a longer one on the grid), so the main wavelength spans kWaveMinCells /
/// kWaveShortest = 5 cells at least.
constexpr double kWaveMinCells = 2.0;  // [cells]

/// The waves of o: the main one first (its amplitude, wavelength and direction, phase 0),
/// then waves − 1 others drawn from o.seed, each with wavelength λ·r (r uniform in
/// [kWaveShortest, kWaveLongest)), direction θ + spread·u (u uniform in [−1, 1)), amplitude
/// A·r²·|cos(θᵢ − θ)| and a phase uniform in [0, 2π). The amplitudes are the square root of
/// Tessendorf's Phillips spectrum, P(k) ∝ |k̂·ŵ|² / k⁴, without its cut-off of the longest
/// waves (the main wave is the longest here). Every ω is sqrt(g·k) (deep water) with the g
/// that gives the main wave its period: g = ω₀² / k₀, ω₀ = 2π / period.
std::vector<Wave> wave_set(const WaveOptions& o);

/// The largest |height| the surface reaches at any time: the sum of the amplitudes
/// [world units].
double wave_height_bound(const WaveOptions& o);

/// The (cells + 1)² vertices at time t [s]: vertex i + j·(cells + 1) at
/// x = size·(i/cells − ½), y = size·(j/cells − ½) (make_plane's), z = the sum of the waves
/// there. Each wave's cosine is split into a factor per column and one per row
/// (cos(a + b) = cos a cos b − sin a sin b), so a vertex costs two multiply-adds a wave.
/// Deterministic: the same o and t give the same doubles.
std::vector<glm::dvec3> wave_positions(const WaveOptions& o, double t_s);

/// What is wrong with o's wavelength that the ranges of its settings do not say ("" when
/// nothing), as a message about the attribute: a main wavelength too short for the grid (its
/// shortest wave would span fewer than kWaveMinCells).
std::string wave_problem(const WaveOptions& o);

}  // namespace inkline
