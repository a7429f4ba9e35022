#include "scene/resolve_page.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/limits.h"
#include "core/units.h"
#include "scene/paper.h"
#include "scene/parse_text.h"

namespace inkline {
namespace {

// The axis nearest to v (ties: x before y before z), as a unit vector with v's sign.
glm::dvec3 nearest_axis(glm::dvec3 v) {
  const glm::dvec3 a = glm::abs(v);
  if (a.x >= a.y && a.x >= a.z) return {v.x > 0 ? 1.0 : -1.0, 0.0, 0.0};
  if (a.y >= a.z) return {0.0, v.y > 0 ? 1.0 : -1.0, 0.0};
  return {0.0, 0.0, v.z > 0 ? 1.0 : -1.0};
}

}  // namespace

Camera view_camera(const Camera& base, const std::string& v) {
  Camera cam = base;
  const glm::dvec3 up = glm::normalize(cam.up);
  // Right: +x made perpendicular to up (+y when up is along x); toward the front viewer: R × U.
  const glm::dvec3 x = std::abs(nearest_axis(up).x) == 1.0 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 right = glm::normalize(x - glm::dot(x, up) * up);
  const glm::dvec3 front = glm::cross(right, up);
  glm::dvec3 dir = front, cam_up = up;  // from the target towards the eye
  if (v == "back") dir = -front;
  else if (v == "right") dir = right;
  else if (v == "left") dir = -right;
  else if (v == "top") dir = up, cam_up = -front;     // the front at the bottom of the view
  else if (v == "bottom") dir = -up, cam_up = front;  // the front at the top
  else if (v == "iso") dir = glm::normalize(right + front + up);
  cam.target = glm::dvec3(0.0);
  cam.eye = dir;
  cam.up = cam_up;
  cam.orthographic = true;
  return cam;
}

std::vector<SheetCell> sheet_cells(bool first_angle) {
  if (first_angle) return {{"front", 1, 0}, {"top", 1, 1}, {"right", 0, 0}, {"iso", 0, 1}};
  return {{"front", 0, 1}, {"top", 0, 0}, {"right", 1, 1}, {"iso", 1, 0}};
}

namespace {

std::string mm_text(double mm) { return format_number(std::round(mm * 100.0) / 100.0) + " mm"; }

}  // namespace

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> names = {"front", "back", "left", "right", "top", "bottom", "iso"};
  return names;
}

void resolve_page(Scene& scene) {
  PageOptions& page = scene.frame.page;
  const std::string& src = scene.source;
  if (page.title.empty()) {
    std::string name = src.substr(src.find_last_of('/') + 1);
    if (const size_t dot = name.find_last_of('.'); dot != std::string::npos && dot > 0) name.resize(dot);
    page.title = name;
  }
  if (scene.sheet && !scene.view.empty())
    throw InputError(src, "'--sheet' draws the front, top, right and iso views: give it or '--view', not both");
  if (!scene.view.empty()) {
    scene.camera = view_camera(scene.camera, scene.view);
    scene.camera_given = false;  // framed automatically, from this direction
  }
  if (scene.sheet) {
    scene.camera = view_camera(scene.camera, "front");  // orthographic, like the sheet's views
    scene.camera_given = false;
  }

  const bool has_page = !page.name.empty(), has_scale = page.scale > 0.0;
  if (page.unit_mm > 0.0 && !has_scale)
    throw InputError(src, "'--units' says what a model unit is for '--scale': give a scale too");
  if (has_scale && !(page.unit_mm > 0.0))
    throw InputError(src, "'--scale' needs '--units' (what one model unit is: mm, cm, m, in or ft)");
  if (has_scale && !scene.camera.orthographic)
    throw InputError(src, "'--scale' needs an orthographic camera: give '--view', or "
                          "<camera projection=\"orthographic\">");
  if (has_scale && page.fit_page)
    throw InputError(src, "'--fit-page' fits the drawing to the page and '--scale' draws it at a "
                          "true scale: give one of them");
  if (page.fit_page && !has_page) throw InputError(src, "'--fit-page' needs a page ('--page')");
  if (page.landscape && !has_page) throw InputError(src, "'--landscape' needs a page ('--page')");
  if (!has_page && !has_scale) return;

  page.on_paper = true;
  const double mm_per_px = kDefaultMmPerPx;  // the page drawn at 96 px per inch
  scene.frame.mm_per_px = mm_per_px;
  Camera& cam = scene.camera;
  if (has_page) {
    double w = page.width_mm, h = page.height_mm;
    if (page.landscape && w < h) std::swap(w, h);  // a size given as WxH keeps its way round otherwise
    page.paper_width_mm = w, page.paper_height_mm = h;
    const double pw = w - 2.0 * page.margin_mm, ph = h - 2.0 * page.margin_mm;
    if (!(pw > 0.0) || !(ph > 0.0))
      throw InputError(src, "the page " + quote(page.name) + " (" + mm_text(w) + " × " + mm_text(h) +
                                ") is smaller than its margins (2 × " + mm_text(page.margin_mm) + ")");
    const double iw = std::round(pw / mm_per_px), ih = std::round(ph / mm_per_px);
    if (iw > limits::kMaxImageSidePx || ih > limits::kMaxImageSidePx)
      throw InputError(src, "the page " + quote(page.name) + " needs an image of " + format_number(iw) + " × " +
                                format_number(ih) + " px at 96 px per inch, more than " +
                                std::to_string(limits::kMaxImageSidePx) + " px a side");
    cam.width = std::max(1, int(iw)), cam.height = std::max(1, int(ih));
    page.offset_px = (glm::dvec2(w, h) / mm_per_px - glm::dvec2(cam.width, cam.height)) * 0.5;
  } else {  // a true scale without a page: the image is the paper, at 96 px per inch
    page.paper_width_mm = cam.width * mm_per_px, page.paper_height_mm = cam.height * mm_per_px;
    page.offset_px = glm::dvec2(0.0);
  }
  if (has_scale) {
    cam.ortho_height = cam.height * mm_per_px / (page.unit_mm * page.scale);
    scene.true_scale = true;
    for (SceneMesh& m : scene.meshes) m.fit = false;  // the model keeps its size
  }
}

}  // namespace inkline
