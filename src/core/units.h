#pragma once
// Lengths on paper: the units a page, a drawing scale and a pen width are given in, and how
// they convert. An output px is a length on paper only through a frame's mm_per_px.

namespace inkline {

constexpr double kMmPerInch = 25.4;          // [mm / in]
constexpr double kPointsPerInch = 72.0;      // PostScript and PDF points [pt / in]
constexpr double kMmPerPoint = kMmPerInch / kPointsPerInch;  // [mm / pt]

/// The size of an output px on paper when no page or scale says otherwise: CSS's 1/96 in
/// [mm / output px].
constexpr double kDefaultMmPerPx = kMmPerInch / 96.0;

}  // namespace inkline
