#pragma once
// Reading paper sizes, lengths on paper and drawing scales as the settings give them
// (--page, --margin, --units, --scale). Each returns nullopt for text it cannot read; the
// settings table turns that into one message naming the option.
#include <optional>
#include <string>
#include <vector>

namespace inkline {

struct PaperSize {
  double width_mm = 0.0, height_mm = 0.0;  // portrait for the named sizes
  bool inches = false;                     // a US size or WxHin
};

/// "A3", "A4", "A5", "letter", "tabloid" (any case), "WxHmm" or "WxHin" (W, H > 0).
std::optional<PaperSize> parse_paper(const std::string& text);
/// The named sizes, for help texts and messages.
const std::vector<std::string>& paper_names();

/// A length on paper: a number with a unit mm, cm, in or pt ("10mm", "0.5in"); a bare
/// number is mm. Never negative. [mm]
std::optional<double> parse_length_mm(const std::string& text);

/// What one model unit is: mm, cm, m, in or ft. [mm]
std::optional<double> parse_unit_mm(const std::string& text);
const std::vector<std::string>& unit_names();

/// A drawing scale "A:B" (paper length : true length, "1:2" = 0.5, "2:1" = 2) or a number
/// (0.5), greater than 0.
std::optional<double> parse_scale(const std::string& text);

/// The scale as the docs write it: "1:2", "2:1", "1:1", else the number.
std::string scale_text(double scale);

}  // namespace inkline
