#pragma once
// Values to feed the settings table (scene/settings.h) in tests.
#include <cmath>
#include <string>

#include "core/errors.h"
#include "scene/parse_text.h"
#include "scene/settings.h"

namespace inkline::test {

/// A Complain that throws the message as an InputError.
[[noreturn]] inline void throw_complaint(const std::string& what) { throw InputError(what); }

/// s.set(t, text), and the message of its complaint ("" when accepted).
template <class T>
std::string try_set(const Setting<T>& s, T& t, const std::string& text) {
  try {
    s.set(t, text, throw_complaint);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A valid value of the setting other than its default, as its text.
template <class T>
std::string other_value(const Setting<T>& s) {
  const std::string d = s.show(T{});
  switch (s.type) {
    case SettingType::Number:
    case SettingType::Whole: {
      const Range& r = s.range;
      const double lo = std::isfinite(r.lo) ? r.lo : -10.0, hi = std::isfinite(r.hi) ? r.hi : lo + 20.0;
      auto pick = [&](double f) {
        const double v = lo + (hi - lo) * f;
        return s.type == SettingType::Whole ? std::floor(v) : v;
      };
      return format_number(format_number(pick(0.37)) == d ? pick(0.61) : pick(0.37));
    }
    case SettingType::Bool: return d == "true" ? "false" : "true";
    case SettingType::Vec3:
    case SettingType::Direction: return "1,2,3";
    case SettingType::Size: return "300x200";
    case SettingType::Choice: return s.choices.back() == d ? s.choices.front() : s.choices.back();
    case SettingType::List: return s.choices.front();
    case SettingType::Color: return "0.5,0.25,0,1";
    case SettingType::Frames: return "3-7";
    case SettingType::Text: return "some-name";
    case SettingType::Path: return "out/some-name.svg";
    case SettingType::Paper: return "A3";
    case SettingType::Length: return "5mm";
    case SettingType::Scale: return "1:4";
    case SettingType::Words: return "Some title";
  }
  return "";
}

}  // namespace inkline::test
