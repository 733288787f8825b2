#pragma once
// FrameWriter's state, shared by frame_writer.cpp and frame_resume.cpp.

#include <filesystem>
#include <string>
#include <vector>

#include "io/atomic_write.hpp"
#include "io/frame_layout.hpp"
#include "io/frame_writer.hpp"
#include "io/hdf5_file.hpp"
#include "io/xdmf.hpp"

namespace wetmix::io {

struct FrameWriter::Impl {
  std::filesystem::path dir;
  h5::Handle file, frames;
  std::vector<XdmfFrame> written;
  std::string fingerprint;

  std::filesystem::path tmp() const { return tmp_path(dir / layout::kFramesFile); }
};

}  // namespace wetmix::io
