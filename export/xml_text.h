#pragma once
// Text written into the XML of an SVG by hand (the document around Cairo's drawing, an
// animated SVG's header and timing): numbers and escaped text.
#include <string>

namespace inkline {

/// The shortest decimal that reads back as v, never in exponent form (SVG sizes, SMIL clock
/// values and keyTimes have none).
std::string decimal(double v);

/// Text as XML character data or an attribute value: markup escaped (& < > "), bytes that
/// XML 1.0 or UTF-8 do not allow (control characters, broken sequences) replaced by '?'.
std::string xml_text(const std::string& s);

}  // namespace inkline
