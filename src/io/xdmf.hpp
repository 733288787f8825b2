#pragma once
// particles.xdmf: an XDMF 3 temporal collection (ParaView's "Xdmf3 Reader")
// with one Polyvertex grid per frame whose data live in particles.h5.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace wetmix::io {

struct XdmfFrame {
  std::size_t index = 0;  // /frames/<index>
  double time = 0.0;      // s
  std::size_t count = 0;  // particles in the frame
};

// The XML text; `h5_name` is the HDF5 file as the XDMF refers to it (relative to
// the XDMF's folder). Frames without particles are left out: an empty
// Polyvertex grid is not something ParaView reads.
std::string xdmf_text(const std::string& h5_name, const std::vector<XdmfFrame>& frames);

// Writes the text to `path` atomically (tmp + rename).
void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const std::vector<XdmfFrame>& frames);

}  // namespace wetmix::io
