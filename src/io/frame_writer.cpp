#include "io/frame_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "core/simulation.hpp"
#include "io/atomic_write.hpp"
#include "io/frame_layout.hpp"
#include "io/frame_writer_impl.hpp"
#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"
#include "io/xdmf.hpp"

#ifndef WETMIX_VERSION
#error "WETMIX_VERSION is defined by src/io/CMakeLists.txt"
#endif

namespace wetmix::io {

namespace fs = std::filesystem;
using core::Vec3;

namespace {

std::vector<std::uint32_t> id_order(const core::ParticleStore& p) {
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.id[a] < p.id[b]; });
  return order;
}

template <class T>
void write_sorted(hid_t group, const char* name, const std::vector<T>& values,
                  const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
  h5::write_array(group, name, out.data(), {out.size()}, true);
}

void write_sorted(hid_t group, const char* name, const std::vector<Vec3>& values,
                  const std::vector<std::uint32_t>& order) {
  std::vector<double> out(3 * order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int c = 0; c < 3; ++c) out[3 * k + c] = values[order[k]][c];
  h5::write_array(group, name, out.data(), {order.size(), 3}, true);
}

void write_bodies(hid_t frame, const std::vector<BodyPose>& bodies) {
  if (bodies.empty()) return;
  h5::Handle group = h5::create_group(frame, layout::kBodies);
  for (const auto& body : bodies) {
    if (body.name.empty() || body.name.find('/') != std::string::npos || body.name == ".")
      throw IoError(h5::file_name(frame), "bodies",
                    "body name '" + body.name + "' is not a valid HDF5 name");
    h5::Handle pose = h5::create_group(group.get(), body.name);
    double rotation[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rotation[3 * i + j] = body.rotation(i, j);  // row-major
    h5::write_array(pose.get(), "rotation", rotation, {3, 3}, false);
    h5::write_array(pose.get(), "translation", body.translation.data(), {3}, false);
    if (!body.load) continue;
    h5::write_array(pose.get(), "force", body.load->force.data(), {3}, false);
    h5::write_array(pose.get(), "torque", body.load->torque.data(), {3}, false);
    h5::write_array(pose.get(), "power", &body.load->power, {1}, false);
  }
}

}  // namespace

FrameWriter::FrameWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

FrameWriter::FrameWriter(const fs::path& dir, const RunHeader& header)
    : impl_(std::make_unique<Impl>()) {
  impl_->dir = dir;
  impl_->fingerprint = header.fingerprint;
  impl_->file = h5::create_file(impl_->tmp().string());
  const hid_t root = impl_->file.get();
  h5::write_string_attribute(root, layout::kVersion, WETMIX_VERSION);
  h5::write_string_attribute(root, layout::kFingerprint, header.fingerprint);
  h5::write_string(root, layout::kCase, header.case_text);
  h5::write_strings(root, layout::kMaterials, header.materials);
  impl_->frames = h5::create_group(root, layout::kFrames);
  h5::flush(root);
  write_xdmf(dir / layout::kXdmfFile, layout::kFramesFile, impl_->written);
}

FrameWriter::FrameWriter(FrameWriter&&) noexcept = default;
FrameWriter& FrameWriter::operator=(FrameWriter&&) noexcept = default;
FrameWriter::~FrameWriter() = default;

void FrameWriter::write_frame(double time, std::uint64_t step, const core::ParticleStore& p,
                              const std::vector<BodyPose>& bodies) {
  if (!impl_ || !impl_->file) throw IoError(final_path().string(), "frames", "writer is closed");
  auto& written = impl_->written;
  if (!written.empty() && time < written.back().time)
    throw IoError(impl_->tmp().string(), "time",
                  fmt::format("frame time {} s is before the previous frame's {} s", time,
                              written.back().time));
  const std::size_t index = written.size();
  h5::Handle frame = h5::create_group(impl_->frames.get(), layout::frame_name(index));
  const auto order = id_order(p);
  write_sorted(frame.get(), layout::kPosition, p.position, order);
  write_sorted(frame.get(), layout::kVelocity, p.velocity, order);
  write_sorted(frame.get(), layout::kAngularVelocity, p.omega, order);
  write_sorted(frame.get(), layout::kRadius, p.radius, order);
  write_sorted(frame.get(), layout::kMaterial, p.material, order);
  write_sorted(frame.get(), layout::kId, p.id, order);
  write_bodies(frame.get(), bodies);
  // The attributes go last: a frame without `step` was cut short by a crash.
  h5::write_attribute(frame.get(), "time", time);
  h5::write_attribute(frame.get(), "step", step);
  frame.reset();
  h5::flush(impl_->file.get());
  written.push_back({index, time, p.size()});
  write_xdmf(impl_->dir / layout::kXdmfFile, layout::kFramesFile, written);
}

void FrameWriter::write_frame(const core::Simulation& sim, const std::vector<BodyPose>& bodies) {
  write_frame(sim.time(), sim.step_count(), sim.particles(), bodies);
}

void FrameWriter::close() {
  if (!impl_ || !impl_->file) return;
  impl_->frames.reset();
  h5::close_file(impl_->file);
  commit_file(impl_->tmp(), final_path());
}

std::size_t FrameWriter::frame_count() const {
  return impl_->written.size();
}
const std::string& FrameWriter::fingerprint() const {
  return impl_->fingerprint;
}
fs::path FrameWriter::final_path() const {
  return impl_->dir / layout::kFramesFile;
}

}  // namespace wetmix::io
