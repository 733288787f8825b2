// `wetmix render DIR_OR_H5`: a run's frames as PNG images (and an mp4 with ffmpeg).
#pragma once

#include <filesystem>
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
};

int render_command(const RenderOptions& options);

}  // namespace wetmix::app
