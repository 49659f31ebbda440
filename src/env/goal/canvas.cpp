#include "canvas.hpp"

#include <cairo.h>

#include <algorithm>
#include <cstring>

#include "finerl/core/error.hpp"

namespace finerl::goal {

struct Canvas::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
};

Canvas::Canvas(int width, int height, double x_min, double x_max, double y_min, double y_max, Rgb bg)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw UsageError("render size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be within 16..8192 on each side");
  impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  impl_->cr = cairo_create(impl_->surface);
  cairo_t* cr = impl_->cr;
  cairo_set_source_rgb(cr, bg.r, bg.g, bg.b);
  cairo_paint(cr);
  // World -> pixels: one scale, the world box centred, y up.
  scale_ = std::min(width / (x_max - x_min), height / (y_max - y_min));
  const double ox = (width - scale_ * (x_max - x_min)) / 2.0, oy = (height - scale_ * (y_max - y_min)) / 2.0;
  cairo_translate(cr, ox - scale_ * x_min, height - oy + scale_ * y_min);
  cairo_scale(cr, scale_, -scale_);
}

Canvas::~Canvas() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

void Canvas::rect(double x0, double y0, double x1, double y1, Rgb c) {
  cairo_t* cr = impl_->cr;
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_fill(cr);
}

void Canvas::rect_outline(double x0, double y0, double x1, double y1, Rgb c, double width_px) {
  cairo_t* cr = impl_->cr;
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, width_px / scale_);
  cairo_stroke(cr);
}

void Canvas::circle(double x, double y, double r, Rgb c, double alpha) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 6.283185307179586);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
  cairo_fill(cr);
}

void Canvas::circle_outline(double x, double y, double r, Rgb c, double width_px, bool dashed) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 6.283185307179586);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, width_px / scale_);
  const double dash = 4.0 / scale_;
  if (dashed) cairo_set_dash(cr, &dash, 1, 0.0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, double width_px) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, width_px / scale_);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
}

void Canvas::polygon(const double* xs, const double* ys, int n, Rgb c, double alpha) {
  if (n < 3) return;
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_move_to(cr, xs[0], ys[0]);
  for (int i = 1; i < n; ++i) cairo_line_to(cr, xs[i], ys[i]);
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
  cairo_fill(cr);
}

void Canvas::text(double x, double y, const std::string& s, Rgb c, double size_px) {
  cairo_t* cr = impl_->cr;
  double px = x, py = y;
  cairo_user_to_device(cr, &px, &py);
  text_px(px, py, s, c, size_px);
}

void Canvas::text_px(double px, double py, const std::string& s, Rgb c, double size_px) {
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_identity_matrix(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_move_to(cr, px, py);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

void Canvas::to_frame(Frame& out) const {
  cairo_surface_flush(impl_->surface);
  const unsigned char* data = cairo_image_surface_get_data(impl_->surface);
  const int stride = cairo_image_surface_get_stride(impl_->surface);
  out.width = width_;
  out.height = height_;
  out.rgb.resize(static_cast<size_t>(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const unsigned char* row = data + static_cast<ptrdiff_t>(y) * stride;
    uint8_t* dst = out.rgb.data() + static_cast<size_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x) {
      uint32_t p;  // xRGB in native endianness
      std::memcpy(&p, row + 4 * x, sizeof p);
      dst[3 * x + 0] = static_cast<uint8_t>((p >> 16) & 0xff);
      dst[3 * x + 1] = static_cast<uint8_t>((p >> 8) & 0xff);
      dst[3 * x + 2] = static_cast<uint8_t>(p & 0xff);
    }
  }
}

}  // namespace finerl::goal
