// FrameWriter::reopen_for_resume: drop the frames past the checkpoint, append.
#include <algorithm>
#include <utility>

#include "io/frame_writer_impl.hpp"
#include "io/io_error.hpp"

namespace wetmix::io {

namespace fs = std::filesystem;

namespace {

// /frames children as (index, name), by index.
std::vector<std::pair<std::size_t, std::string>> frames_by_index(hid_t frames) {
  std::vector<std::pair<std::size_t, std::string>> out;
  for (const auto& name : h5::children(frames)) {
    std::size_t k = 0;
    if (!layout::parse_frame_name(name, k))
      throw IoError(h5::file_name(frames), std::string("frames/") + name, "not a frame group");
    out.emplace_back(k, name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A frame is kept if it is complete (has `step`, written last) and not later
// than the checkpoint; everything from the first frame that is not is deleted.
std::vector<XdmfFrame> truncate_frames(hid_t frames, double upto_time) {
  std::vector<XdmfFrame> kept;
  bool cutting = false;
  for (const auto& [k, name] : frames_by_index(frames)) {
    if (!cutting) {
      h5::Handle g = h5::open_group(frames, name);
      cutting = k != kept.size() || !h5::has_attribute(g.get(), "step") ||
                h5::read_attribute<double>(g.get(), "time") > upto_time;
      if (!cutting)
        kept.push_back({k, h5::read_attribute<double>(g.get(), "time"),
                        static_cast<std::size_t>(h5::shape(g.get(), layout::kId).at(0))});
    }
    if (cutting) h5::remove(frames, name);
  }
  return kept;
}

}  // namespace

FrameWriter FrameWriter::reopen_for_resume(const fs::path& dir, double upto_time) {
  auto impl = std::make_unique<Impl>();
  impl->dir = dir;
  const fs::path final_file = dir / layout::kFramesFile;
  if (!fs::exists(impl->tmp())) {
    if (!fs::exists(final_file))
      throw IoError(final_file.string(), "file", "no particles.h5 or particles.h5.tmp to resume");
    commit_file(final_file, impl->tmp());  // never modify the file under its final name
  }
  impl->file = h5::open_file(impl->tmp().string(), true);
  impl->fingerprint = h5::read_string_attribute(impl->file.get(), layout::kFingerprint);
  impl->frames = h5::open_group(impl->file.get(), layout::kFrames);
  impl->written = truncate_frames(impl->frames.get(), upto_time);
  h5::flush(impl->file.get());
  write_xdmf(dir / layout::kXdmfFile, layout::kFramesFile, impl->written);
  return FrameWriter(std::move(impl));
}

}  // namespace wetmix::io
