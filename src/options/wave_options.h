#pragma once
// The wave surface of <mesh procedural="wave"> (docs/scene-format.md): a square height field
// moved by a few directional waves in the spirit of Tessendorf's "Simulating Ocean Water"
// (deep-water dispersion, a Phillips-like share of amplitude per wave), for the deforming
// waves of the pen-and-ink paper's Fig. 8(c). Plain data; scene/wave_surface.h evaluates it.

namespace inkline {

struct WaveOptions {
  double size = 2.0;  // side of the square, centred at the origin in the z = 0 plane [world units]
  int cells = 96;     // grid cells along each side (2 · cells² triangles)
  /// The main wave: half its crest-to-trough height, its length, and the direction it
  /// travels in the xy plane (0 = +x, 90 = +y, counter-clockwise seen from +z).
  double amplitude = 0.04;     // [world units]
  double wavelength = 0.5;     // [world units]
  double direction_deg = 90.0;  // [degrees]
  /// How many waves in all: the main one and waves − 1 others, each shorter (0.4 to 0.9 of
  /// the wavelength), travelling within ±spread of the main direction, with a random phase.
  int waves = 4;
  double spread_deg = 30.0;  // [degrees]
  /// The main wave's period; the others' follow deep-water dispersion ω = sqrt(g·k) with the
  /// g this period implies, so that longer waves travel faster.
  double period_s = 1.5;  // [s]
  /// Picks the other waves' directions, wavelengths and phases (SplitMix64).
  int seed = 1;
};

}  // namespace inkline
