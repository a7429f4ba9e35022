#include "core/edge_kind.h"

#include <sstream>

namespace inkline {

std::string to_string(EdgeKind k) {
  std::string s;
  auto add = [&](EdgeKind bit, const char* name) {
    if (any(k & bit)) s += (s.empty() ? "" : ",") + std::string(name);
  };
  add(EdgeKind::Silhouette, "silhouette");
  add(EdgeKind::Border, "border");
  add(EdgeKind::Crease, "crease");
  return s.empty() ? "none" : s;
}

bool parse_edge_kinds(const std::string& text, EdgeKind& out) {
  EdgeKind kinds = EdgeKind::None;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "silhouette") kinds = kinds | EdgeKind::Silhouette;
    else if (name == "border") kinds = kinds | EdgeKind::Border;
    else if (name == "crease") kinds = kinds | EdgeKind::Crease;
    else if (name == "all") kinds = EdgeKind::All;
    else if (name == "none") continue;
    else return false;
  }
  out = kinds;
  return true;
}

}  // namespace inkline
