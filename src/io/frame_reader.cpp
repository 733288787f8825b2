#include "io/frame_reader.hpp"

#include <fmt/format.h>

#include "io/atomic_write.hpp"
#include "io/frame_layout.hpp"
#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"

namespace wetmix::io {

namespace fs = std::filesystem;
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "Vector3d rows are read in place");

struct FrameReader::Impl {
  fs::path path;
  h5::Handle file, frames;
  std::vector<double> times;
  std::string case_text, fingerprint, version;
  std::vector<std::string> materials;
};

namespace {

fs::path resolve(const fs::path& dir_or_h5) {
  if (!fs::is_directory(dir_or_h5)) return dir_or_h5;
  const fs::path final_file = dir_or_h5 / layout::kFramesFile;
  if (fs::exists(final_file)) return final_file;
  if (fs::exists(tmp_path(final_file))) return tmp_path(final_file);
  throw IoError(final_file.string(), "file", "no particles.h5 or particles.h5.tmp in the folder");
}

// Frames 0, 1, … while they are present and complete (`step` is written last).
std::vector<double> complete_frame_times(hid_t frames) {
  std::vector<double> times;
  for (;;) {
    const std::string name = layout::frame_name(times.size());
    if (!h5::exists(frames, name)) break;
    h5::Handle g = h5::open_group(frames, name);
    if (!h5::has_attribute(g.get(), "step")) break;
    times.push_back(h5::read_attribute<double>(g.get(), "time"));
  }
  return times;
}

void read_vectors(hid_t g, const char* name, std::size_t n, std::vector<Eigen::Vector3d>& out) {
  out.resize(n);
  h5::read_array(g, name, h5::rows_data(out), {n, 3});
}

std::map<std::string, BodyPose> read_bodies(hid_t frame) {
  std::map<std::string, BodyPose> out;
  if (!h5::exists(frame, layout::kBodies)) return out;
  h5::Handle group = h5::open_group(frame, layout::kBodies);
  for (const auto& name : h5::children(group.get())) {
    h5::Handle pose = h5::open_group(group.get(), name);
    BodyPose body;
    body.name = name;
    double rotation[9];
    h5::read_array(pose.get(), "rotation", rotation, {3, 3});
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) body.rotation(i, j) = rotation[3 * i + j];
    h5::read_array(pose.get(), "translation", body.translation.data(), {3});
    if (h5::exists(pose.get(), "force")) {
      BodyLoad& load = body.load.emplace();
      h5::read_array(pose.get(), "force", load.force.data(), {3});
      h5::read_array(pose.get(), "torque", load.torque.data(), {3});
      h5::read_array(pose.get(), "power", &load.power, {1});
    }
    out.emplace(name, body);
  }
  return out;
}

}  // namespace

FrameReader::FrameReader(const fs::path& dir_or_h5) : impl_(std::make_unique<Impl>()) {
  impl_->path = resolve(dir_or_h5);
  impl_->file = h5::open_file(impl_->path.string(), false);
  const hid_t root = impl_->file.get();
  impl_->version = h5::read_string_attribute(root, layout::kVersion);
  impl_->fingerprint = h5::read_string_attribute(root, layout::kFingerprint);
  impl_->case_text = h5::read_string(root, layout::kCase);
  impl_->materials = h5::read_strings(root, layout::kMaterials);
  impl_->frames = h5::open_group(root, layout::kFrames);
  impl_->times = complete_frame_times(impl_->frames.get());
}

FrameReader::FrameReader(FrameReader&&) noexcept = default;
FrameReader& FrameReader::operator=(FrameReader&&) noexcept = default;
FrameReader::~FrameReader() = default;

FrameData FrameReader::read(std::size_t k) const {
  if (k >= frame_count())
    throw IoError(impl_->path.string(), "frames",
                  fmt::format("frame {} requested, the file has {}", k, frame_count()));
  h5::Handle g = h5::open_group(impl_->frames.get(), layout::frame_name(k));
  FrameData f;
  f.time = h5::read_attribute<double>(g.get(), "time");
  f.step = h5::read_attribute<std::uint64_t>(g.get(), "step");
  f.ids = h5::read_vector<std::uint32_t>(g.get(), layout::kId);
  const std::size_t n = f.ids.size();
  read_vectors(g.get(), layout::kPosition, n, f.positions);
  read_vectors(g.get(), layout::kVelocity, n, f.velocities);
  read_vectors(g.get(), layout::kAngularVelocity, n, f.angular_velocities);
  f.radii.resize(n);
  h5::read_array(g.get(), layout::kRadius, f.radii.data(), {n});
  f.materials.resize(n);
  h5::read_array(g.get(), layout::kMaterial, f.materials.data(), {n});
  f.bodies = read_bodies(g.get());
  return f;
}

std::size_t FrameReader::frame_count() const {
  return impl_->times.size();
}
const std::vector<double>& FrameReader::times() const {
  return impl_->times;
}
const fs::path& FrameReader::path() const {
  return impl_->path;
}
const std::string& FrameReader::case_text() const {
  return impl_->case_text;
}
const std::vector<std::string>& FrameReader::materials() const {
  return impl_->materials;
}
const std::string& FrameReader::fingerprint() const {
  return impl_->fingerprint;
}
const std::string& FrameReader::version() const {
  return impl_->version;
}

}  // namespace wetmix::io
