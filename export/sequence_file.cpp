#include "export/sequence_file.h"

#include <algorithm>
#include <cairo-pdf.h>
#include <cairo.h>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <pugixml.hpp>
#include <set>

#include "core/errors.h"
#include "core/temp_file.h"
#include "export/draw_frame.h"
#include "export/encode_frame.h"
#include "export/xml_text.h"
#include "export/write_frame.h"

namespace fs = std::filesystem;

namespace inkline {
namespace {

// The temporary file, written as the frames come. The first failed write is remembered:
// append() (Cairo's stream, which must not throw) returns false from then on, write() and
// close() throw InputError naming the target.
class Output {
 public:
  Output(const std::string& tmp_path, const std::string& target) : target_(target) {
    file_ = std::fopen(tmp_path.c_str(), "wb");
    if (!file_) throw InputError(target, std::string("cannot write: ") + std::strerror(errno));
  }
  ~Output() {
    if (file_) std::fclose(file_);
  }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  bool append(const char* data, size_t size) {
    if (error_ == 0 && std::fwrite(data, 1, size, file_) != size) error_ = errno ? errno : EIO;
    return error_ == 0;
  }
  void write(const std::string& text) {
    if (!append(text.data(), text.size())) fail();
  }
  void close() {  // flushes and closes the file
    if (std::fclose(file_) != 0 && error_ == 0) error_ = errno ? errno : EIO;
    file_ = nullptr;
    if (error_ != 0) fail();
  }
  /// Throws the first failed write's error, if there was one (Cairo says only "write error").
  void check() const {
    if (error_ != 0) fail();
  }

 private:
  [[noreturn]] void fail() const { throw InputError(target_, std::string("cannot write: ") + std::strerror(error_)); }

  std::string target_;
  std::FILE* file_ = nullptr;
  int error_ = 0;  // errno of the first failed write, 0 while none failed
};

cairo_status_t write_to_output(void* closure, const unsigned char* data, unsigned int length) {
  const bool ok = static_cast<Output*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return ok ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

// How one format lays the frames into the file.
class Writer {
 public:
  virtual ~Writer() = default;
  // Writes the index-th frame (from 0); its size has been checked.
  virtual void add(const Frame& frame, int index) = 0;
  // Writes what follows the last frame.
  virtual void finish() = 0;
};

// One Cairo PDF surface streamed into the file: a page per frame.
class PdfWriter final : public Writer {
 public:
  PdfWriter(Output& out, const std::string& path) : out_(out), path_(path) {}
  ~PdfWriter() override {
    if (surface_) cairo_surface_destroy(surface_);
  }
  void add(const Frame& frame, int) override {
    const PageBox box = page_box(frame);
    if (!surface_) {  // sized by the first frame, as every page is
      surface_ = cairo_pdf_surface_create_for_stream(write_to_output, &out_, box.width_pt, box.height_pt);
      set_pdf_metadata(surface_, frame);
    }
    out_.check();
    check_cairo(cairo_surface_status(surface_), path_);
    cairo_t* cr = cairo_create(surface_);
    if (box.pt_per_px != 1.0) cairo_scale(cr, box.pt_per_px, box.pt_per_px);
    draw_frame(cr, frame);
    cairo_show_page(cr);
    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    out_.check();
    check_cairo(st, path_);
  }
  void finish() override {
    cairo_surface_finish(surface_);
    out_.check();
    check_cairo(cairo_surface_status(surface_), path_);
  }

 private:
  Output& out_;
  std::string path_;
  cairo_surface_t* surface_ = nullptr;
};

struct StringWriter : pugi::xml_writer {
  std::string text;
  void write(const void* data, size_t size) override { text.append(static_cast<const char*>(data), size); }
};

// Every id in node and below gets the prefix, and so does every reference ("#id" or
// "url(#id)"): what a frame's references name are its own ids.
void prefix_ids(pugi::xml_node node, const std::string& prefix) {
  for (pugi::xml_attribute a : node.attributes()) {
    std::string v = a.value();
    if (std::string(a.name()) == "id") v.insert(0, prefix);
    else if (!v.empty() && v[0] == '#') v.insert(1, prefix);
    for (size_t at = v.find("url(#"); at != std::string::npos; at = v.find("url(#", at + 1)) v.insert(at + 5, prefix);
    a.set_value(v.c_str());
  }
  for (pugi::xml_node child : node.children()) prefix_ids(child, prefix);
}

// One self-contained SVG: Cairo's root element taken from the first frame, then a group
// per frame holding Cairo's drawing of it and the <animate> that shows it in its turn.
class SvgWriter final : public Writer {
 public:
  SvgWriter(Output& out, const std::string& path, int frame_count, double fps)
      : out_(out), path_(path), frame_count_(frame_count), fps_(fps) {}

  void add(const Frame& frame, int index) override {
    const std::string id = expand_pattern("frame-####", frame.number);
    if (!ids_.insert(id).second)
      throw InternalError(path_ + ": frame number " + std::to_string(frame.number) + " added twice");
    const std::string svg = encode_frame(frame, FileFormat::Svg, path_);
    pugi::xml_document doc;
    if (!doc.load_buffer(svg.data(), svg.size()))
      throw InternalError(path_ + ": Cairo's SVG of frame " + std::to_string(frame.number) + " does not parse");
    pugi::xml_node root = doc.document_element();
    if (!started_) out_.write(header(root));
    // The document's title, description and metadata once, before the frames; the frames'
    // groups hold their layers.
    for (const char* name : {"title", "desc", "metadata"})
      while (pugi::xml_node c = root.child(name)) {
        if (!started_) {
          if (pugi::xml_node type = c.select_node("//dc:type").node())  // it plays: a moving image
            type.attribute("rdf:resource") = "http://purl.org/dc/dcmitype/MovingImage";
          StringWriter w;
          c.print(w, "", pugi::format_raw | pugi::format_no_declaration);
          out_.write(w.text + "\n");
        }
        root.remove_child(c);
      }
    started_ = true;
    pugi::xml_node g = doc.append_child("g");
    g.append_attribute("id") = id.c_str();
    if (index > 0) g.append_attribute("visibility") = "hidden";  // what a still viewer shows: frame 0
    append_timing(g, index);
    // Cairo's drawing; its ids (the group "surface1" in every frame) made the frame's own.
    for (pugi::xml_node c : root.children()) prefix_ids(c, id + "-");
    while (pugi::xml_node c = root.first_child()) g.append_move(c);
    StringWriter w;
    g.print(w, "", pugi::format_indent | pugi::format_no_declaration);
    out_.write(w.text);
  }
  void finish() override { out_.write("</svg>\n"); }

 private:
  // The XML declaration and Cairo's <svg> start tag (namespaces, width and height in px,
  // viewBox, version), as the single-frame SVG has them.
  static std::string header(pugi::xml_node root) {
    std::string h = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg";
    for (pugi::xml_attribute a : root.attributes())
      h += std::string(" ") + a.name() + "=\"" + xml_text(a.value()) + "\"";
    return h + ">\n";
  }

  // Frame `index` is visible during [index, index + 1) / frame_count of each cycle of
  // frame_count / fps s, hidden otherwise: a discrete animation of its visibility.
  void append_timing(pugi::xml_node g, int index) const {
    std::string values, key_times;
    const auto key = [&](const char* value, int k) {
      values += (values.empty() ? "" : ";") + std::string(value);
      key_times += (key_times.empty() ? "" : ";") + decimal(double(k) / frame_count_);
    };
    if (index > 0) key("hidden", 0);
    key("visible", index);
    if (index + 1 < frame_count_) key("hidden", index + 1);
    pugi::xml_node a = g.append_child("animate");
    a.append_attribute("attributeName") = "visibility";
    a.append_attribute("calcMode") = "discrete";
    a.append_attribute("values") = values.c_str();
    a.append_attribute("keyTimes") = key_times.c_str();
    a.append_attribute("dur") = (decimal(frame_count_ / fps_) + "s").c_str();
    a.append_attribute("repeatCount") = "indefinite";
  }

  Output& out_;
  std::string path_;
  int frame_count_;
  double fps_;
  std::set<std::string> ids_;  // the frame groups' ids so far
  bool started_ = false;       // the header is written
};

// The sequence format of a path: .pdf or .svg, case-insensitive.
FileFormat sequence_format(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pdf") return FileFormat::Pdf;
  if (ext == ".svg") return FileFormat::Svg;
  throw InputError(path, "unknown sequence format " + quote(ext) + " (use .pdf for a page per frame or .svg to animate)");
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

// Destroyed in reverse order: the writer (which may still write to the file), the file,
// then the temporary name, removed unless committed.
struct SequenceFile::Impl {
  Impl(const std::string& path, FileFormat format, int frame_count, double fps)
      : tmp(path), out(tmp.path(), path) {
    if (format == FileFormat::Pdf) writer = std::make_unique<PdfWriter>(out, path);
    else writer = std::make_unique<SvgWriter>(out, path, frame_count, fps);
  }
  TempFile tmp;
  Output out;
  std::unique_ptr<Writer> writer;
};

SequenceFile::SequenceFile(const std::string& path, int frame_count, double fps)
    : path_(path), frame_count_(frame_count) {
  const FileFormat format = sequence_format(path);
  if (frame_count < 1) throw InternalError(path + ": a sequence of " + std::to_string(frame_count) + " frames");
  if (!(fps > 0.0) || !std::isfinite(fps)) throw InternalError(path + ": a sequence at " + decimal(fps) + " fps");
  make_parent_folders(path);
  impl_ = std::make_unique<Impl>(path, format, frame_count, fps);
}

SequenceFile::~SequenceFile() = default;

void SequenceFile::add(const Frame& frame) {
  if (finished_) throw InternalError(path_ + ": a frame added after finish()");
  if (added_ == frame_count_)
    throw InternalError(path_ + ": more than the " + std::to_string(frame_count_) + " frames announced");
  if (added_ == 0) {
    width_ = frame.width;
    height_ = frame.height;
  } else if (frame.width != width_ || frame.height != height_) {
    throw InputError(path_, "frame " + std::to_string(frame.number) + " is " + size_text(frame.width, frame.height) +
                                " px, the sequence's first frame " + size_text(width_, height_) + " px");
  }
  impl_->writer->add(frame, added_);
  ++added_;
}

void SequenceFile::finish() {
  if (finished_) throw InternalError(path_ + ": finish() called twice");
  if (added_ < frame_count_)
    throw InputError(path_, "only " + std::to_string(added_) + " of the sequence's " + std::to_string(frame_count_) +
                                " frames were given");
  finished_ = true;  // a failed completion is not retried: the destructor removes the file
  impl_->writer->finish();
  impl_->out.close();
}

TempFile& SequenceFile::finished_file() {
  if (!finished_ || committed_) throw InternalError(path_ + ": finished_file() before finish() or after commit()");
  committed_ = true;  // whoever takes it commits it
  return impl_->tmp;
}

void SequenceFile::commit() {
  if (!finished_ || committed_) throw InternalError(path_ + ": commit() before finish() or twice");
  committed_ = true;
  impl_->tmp.commit();
}

}  // namespace inkline
