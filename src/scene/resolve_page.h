#pragma once
// From the paper and view settings to the camera and page the frames are drawn with
// (docs/scene-format.md, "Paper and scale" and "Standard views").
#include <string>
#include <vector>

#include "scene/scene.h"

namespace inkline {

/// The standard views --view names: front, back, left, right, top, bottom, iso.
const std::vector<std::string>& view_names();

/// The camera of a standard view (view_names()) from base's up, as --view makes it:
/// orthographic, looking at the origin from a unit distance (framing moves it).
Camera view_camera(const Camera& base, const std::string& view);

/// The views of a sheet and where each lies on it, in the order drawn: which of the page's
/// four quarters (column, row from the top-left) each takes, in first- or third-angle
/// projection (ISO 128-30): first-angle puts the top view below the front view and the right
/// view to its left; third-angle puts them above and to the right. The iso view takes the
/// quarter left over.
struct SheetCell {
  std::string view;
  int column = 0, row = 0;
};
std::vector<SheetCell> sheet_cells(bool first_angle);

/// Resolves scene.view and scene.frame.page in place:
/// - a view sets the camera's eye direction and up from the axes of camera.up (up U, right R
///   = +x, or +y when U is along x; the front view looks at the model from R × U), makes it
///   orthographic and framed automatically;
/// - a page sets the image size (the printable area at 96 px per inch), frame.mm_per_px and
///   where the image lies on the page; --scale sets the orthographic height of the view for
///   the true scale, turns fitting off and keeps the framing from zooming;
/// - an empty title becomes the input's file name without its folder and extension.
/// Throws InputError naming scene.source and the option for what cannot be: a page smaller
/// than its margins, --scale without --units or with a perspective camera, --units or
/// --fit-page alone, --fit-page with --scale, a page too large for an image.
void resolve_page(Scene& scene);

}  // namespace inkline
