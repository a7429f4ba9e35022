#include "scene/paper.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/units.h"
#include "scene/parse_text.h"

namespace inkline {
namespace {

// A finite number > 0 (or ≥ 0 when zero_ok).
std::optional<double> positive(const std::string& text, bool zero_ok = false) {
  const std::optional<double> v = parse_double(trim(text));
  if (!v || !std::isfinite(*v) || *v < 0.0 || (!zero_ok && *v == 0.0)) return std::nullopt;
  return v;
}

// The number and unit of "12.5mm": the unit is the trailing letters.
std::pair<std::string, std::string> number_and_unit(const std::string& text) {
  const std::string t = lower(trim(text));
  size_t u = t.size();
  while (u > 0 && std::isalpha(static_cast<unsigned char>(t[u - 1]))) --u;
  return {t.substr(0, u), t.substr(u)};
}

}  // namespace

const std::vector<std::string>& paper_names() {
  static const std::vector<std::string> names = {"A3", "A4", "A5", "letter", "tabloid"};
  return names;
}

std::optional<PaperSize> parse_paper(const std::string& text) {
  const std::string t = lower(trim(text));
  if (t == "a3") return PaperSize{297.0, 420.0, false};
  if (t == "a4") return PaperSize{210.0, 297.0, false};
  if (t == "a5") return PaperSize{148.0, 210.0, false};
  if (t == "letter") return PaperSize{8.5 * kMmPerInch, 11.0 * kMmPerInch, true};
  if (t == "tabloid") return PaperSize{11.0 * kMmPerInch, 17.0 * kMmPerInch, true};
  const auto [number, unit] = number_and_unit(t);
  if (unit != "mm" && unit != "in") return std::nullopt;
  const size_t x = number.find('x');
  if (x == std::string::npos) return std::nullopt;
  const std::optional<double> w = positive(number.substr(0, x)), h = positive(number.substr(x + 1));
  if (!w || !h) return std::nullopt;
  const double k = unit == "in" ? kMmPerInch : 1.0;
  return PaperSize{*w * k, *h * k, unit == "in"};
}

std::optional<double> parse_length_mm(const std::string& text) {
  const auto [number, unit] = number_and_unit(text);
  const std::optional<double> v = positive(number, true);
  if (!v) return std::nullopt;
  if (unit.empty() || unit == "mm") return *v;
  if (unit == "cm") return *v * 10.0;
  if (unit == "in") return *v * kMmPerInch;
  if (unit == "pt") return *v * kMmPerPoint;
  return std::nullopt;
}

const std::vector<std::string>& unit_names() {
  static const std::vector<std::string> names = {"mm", "cm", "m", "in", "ft"};
  return names;
}

std::optional<double> parse_unit_mm(const std::string& text) {
  const std::string t = lower(trim(text));
  if (t == "mm") return 1.0;
  if (t == "cm") return 10.0;
  if (t == "m") return 1000.0;
  if (t == "in") return kMmPerInch;
  if (t == "ft") return 12.0 * kMmPerInch;
  return std::nullopt;
}

std::optional<double> parse_scale(const std::string& text) {
  const std::string t = trim(text);
  const size_t colon = t.find(':');
  if (colon == std::string::npos) return positive(t);
  const std::optional<double> a = positive(t.substr(0, colon)), b = positive(t.substr(colon + 1));
  if (!a || !b || !std::isfinite(*a / *b) || !(*a / *b > 0.0)) return std::nullopt;
  return *a / *b;
}

std::string scale_text(double scale) {
  auto whole = [](double v) { return v == std::floor(v) && v < 1e9; };
  if (scale >= 1.0 && whole(scale)) return std::to_string(int64_t(scale)) + ":1";
  if (scale > 0.0 && scale < 1.0 && whole(1.0 / scale)) return "1:" + std::to_string(int64_t(1.0 / scale));
  return format_number(scale);
}

}  // namespace inkline
