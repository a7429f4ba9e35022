#pragma once
// The paper a drawing is made for (--page, --landscape, --margin, --fit-page, --units,
// --scale, --title, --description; <output page …>) and where the drawing lands on it.
// Plain data: the scene's settings set the first part, resolve_page (src/scene/) the rest.
#include <string>

#include <glm/glm.hpp>

namespace inkline {

struct PageOptions {
  // As given.
  std::string name;                        // "A4", "letter", "200x100mm": empty = no page
  double width_mm = 0.0, height_mm = 0.0;  // the paper as named (portrait for A- and US sizes)
  bool inches = false;                     // named in inches (letter, tabloid, WxHin): the SVG says in
  bool landscape = false;                  // the longer side across
  double margin_mm = 10.0;                 // on every side of the printable area [mm]
  bool fit_page = false;                   // asked for (the default with a page, unless --scale)
  double unit_mm = 0.0;                    // --units: what one model unit is [mm]; 0 = not given
  double scale = 0.0;                      // --scale: paper length / true length [1]; 0 = not given
  std::string title, description;          // the document's metadata; title "" = the input's name

  // Resolved (resolve_page): what the frames are drawn with.
  bool on_paper = false;                   // a page or a scale was given: the files are sized on paper
  double paper_width_mm = 0.0, paper_height_mm = 0.0;  // as drawn (landscape applied)
  glm::dvec2 offset_px{0.0};               // where the image's top-left corner lies on the page [output px]
};

}  // namespace inkline
