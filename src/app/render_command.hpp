// `wetmix render DIR_OR_H5`: a run's frames as PNG images (and an mp4 with ffmpeg), or with
// --view one of the paper's figure views as OUTPUT/NAME.png (default OUTPUT: DIR/views).
#pragma once

#include <filesystem>
#include <limits>
#include <string>

namespace wetmix::app {

struct RenderOptions {
  std::filesystem::path input;
  int every = 1;
  std::string color_by;  // empty: the case's [render] color_by
  std::string camera;    // empty: the case's camera
  std::string size;      // "WIDTHxHEIGHT", empty: the case's
  std::filesystem::path output;
  bool video = false;
  std::string view;  // heap|mixing|discharge|sampler: one figure view (render_views.hpp)
  double time = std::numeric_limits<double>::quiet_NaN();  // --view: the frame nearest this
};

int render_command(const RenderOptions& options);

}  // namespace wetmix::app
