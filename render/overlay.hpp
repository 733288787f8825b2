#pragma once
// 2-D overlays painted on the read-back image: text in the project's bitmap
// font, the colour legend bar, the caption and the scale bar.
#include <Eigen/Core>
#include <string>
#include <string_view>

#include "render/image.hpp"
#include "render/scene.hpp"

namespace wetmix::render {

// Blends `colour` over the rectangle (clipped to the image) with weight `alpha`.
void fill_rect(Image& image, int x, int y, int width, int height, const Eigen::Vector3f& colour,
               float alpha = 1);

// Width and height in pixels of one line of text at integer magnification `scale`.
int text_width(std::string_view text, int scale);
int text_height(int scale);

// Draws one line of UTF-8 text with its top-left corner at (x, y).
void draw_text(Image& image, std::string_view text, int x, int y, int scale,
               const Eigen::Vector3f& colour);

// Text magnification for an image: 1 up to 359 rows, 2 at 720 rows, …
int overlay_scale(const Image& image);

// Vertical colour bar at the right edge, labelled min … max, titled legend.label.
void draw_legend(Image& image, const Legend& legend);

// One line of text centred on image point (x, y), on a light panel.
void draw_label(Image& image, std::string_view text, double x, double y);

// Caption text at the top-left corner.
void draw_caption(Image& image, std::string_view caption);

// Bar of `length_m` at the bottom-left, labelled ("50 mm"). Throws RenderError
// when the bar would be shorter than 4 pixels or wider than the image.
void draw_scale_bar(Image& image, double length_m, double pixels_per_metre);

// "t = 1.250 s"
std::string time_stamp(double seconds);
// "5 mm", "0.25 m", "120 mm", "2 m"
std::string format_length(double metres);
// Three significant digits, e.g. "0.125", "1.5e+03".
std::string format_number(double value);

}  // namespace wetmix::render
