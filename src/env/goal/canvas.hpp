#pragma once
// A small 2-D drawing surface for the goal tasks' pictures (Drawbridge, Platforms), drawn with Cairo
// (anti-aliased shapes and text) into an RGB Frame. Coordinates are world units with y up, mapped onto the
// image with one scale for both axes (the world box is centred; the rest is background).
#include <memory>
#include <string>

#include "finerl/env/env.hpp"

namespace finerl::goal {

struct Rgb {
  double r, g, b;  // 0..1
};

class Canvas {
 public:
  // Throws UsageError if the size is outside 16..8192 per side.
  Canvas(int width, int height, double x_min, double x_max, double y_min, double y_max, Rgb background);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void rect(double x0, double y0, double x1, double y1, Rgb fill);
  void rect_outline(double x0, double y0, double x1, double y1, Rgb stroke, double width_px);
  void circle(double x, double y, double r, Rgb fill, double alpha = 1.0);
  void circle_outline(double x, double y, double r, Rgb stroke, double width_px, bool dashed = false);
  void line(double x0, double y0, double x1, double y1, Rgb stroke, double width_px);
  // A closed polygon through n points (xs, ys).
  void polygon(const double* xs, const double* ys, int n, Rgb fill, double alpha = 1.0);
  // Text with its baseline at (x, y) world, size in pixels.
  void text(double x, double y, const std::string& s, Rgb colour, double size_px);
  // Text at pixel position (from the top-left corner).
  void text_px(double px, double py, const std::string& s, Rgb colour, double size_px);
  double pixels_per_unit() const { return scale_; }
  void to_frame(Frame& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  double scale_ = 1.0;
};

}  // namespace finerl::goal
