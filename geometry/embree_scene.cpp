// Embree device and BVH of one mesh, in single precision (used for culling only).
#include <embree3/rtcore.h>

#include <cfloat>
#include <cstring>
#include <string>

#include "geometry/errors.hpp"
#include "geometry/scene_impl.hpp"

namespace wetmix::geometry {
namespace {

void check_device(RTCDevice device, const std::string& source, const char* step) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) {
    throw MeshError(source, std::string("Embree failed to ") + step + " (error code " +
                                std::to_string(static_cast<int>(code)) + ")");
  }
}

void fill_buffers(RTCGeometry geometry, const TriangleMesh& mesh) {
  auto* xyz = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) xyz[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  }
  auto* corners = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  static_assert(sizeof(Triangle) == 3 * sizeof(unsigned));
  std::memcpy(corners, mesh.triangles.data(), mesh.triangles.size() * sizeof(Triangle));
}

}  // namespace

MeshScene::Impl::~Impl() {
  if (scene != nullptr) rtcReleaseScene(scene);
  if (device != nullptr) rtcReleaseDevice(device);
}

void build_embree_scene(MeshScene::Impl& impl) {
  const std::string& source = impl.mesh.source;
  impl.device = rtcNewDevice(nullptr);
  if (impl.device == nullptr) throw MeshError(source, "Embree could not create a device");
  impl.scene = rtcNewScene(impl.device);
  rtcSetSceneBuildQuality(impl.scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(impl.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  fill_buffers(geometry, impl.mesh);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl.scene);
  check_device(impl.device, source, "build the scene");
  // Vertices rounded to float move by at most half an ulp of the largest
  // coordinate; four ulps of margin keeps every triangle within reach.
  const double largest =
      impl.bounds.min().cwiseAbs().cwiseMax(impl.bounds.max().cwiseAbs()).maxCoeff();
  impl.float_padding = 4.0 * FLT_EPSILON * (largest + impl.bounds.diagonal().norm());
}

}  // namespace wetmix::geometry
