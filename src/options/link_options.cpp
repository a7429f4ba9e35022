#include "options/link_options.h"

#include <cstring>

namespace inkline {

const char* to_string(LinkMode m) {
  return m == LinkMode::Naive ? "naive" : m == LinkMode::Particles ? "particles" : "hybrid";
}

bool parse_link_mode(const char* text, LinkMode& out) {
  if (std::strcmp(text, "hybrid") == 0) out = LinkMode::Hybrid;
  else if (std::strcmp(text, "naive") == 0) out = LinkMode::Naive;
  else if (std::strcmp(text, "particles") == 0) out = LinkMode::Particles;
  else return false;
  return true;
}

}  // namespace inkline
