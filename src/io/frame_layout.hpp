#pragma once
// Names inside particles.h5 shared by the writer, the reader and the XDMF
// sidecar (docs/outputs.md lists them with units).

#include <string>

namespace wetmix::io::layout {

inline constexpr const char* kFramesFile = "particles.h5";
inline constexpr const char* kXdmfFile = "particles.xdmf";
inline constexpr const char* kFrames = "frames";
inline constexpr const char* kBodies = "bodies";
inline constexpr const char* kCase = "case";
inline constexpr const char* kMaterials = "materials";
inline constexpr const char* kVersion = "wetmix_version";
inline constexpr const char* kFingerprint = "fingerprint";

// Per-particle datasets of a frame, in the order the XDMF lists them.
inline constexpr const char* kPosition = "position";
inline constexpr const char* kVelocity = "velocity";
inline constexpr const char* kAngularVelocity = "angular_velocity";
inline constexpr const char* kRadius = "radius";
inline constexpr const char* kMaterial = "material";
inline constexpr const char* kId = "id";

// Frame k's group name below /frames: five digits, more when k ≥ 100000.
std::string frame_name(std::size_t k);
// The inverse; false for a name that is not all digits.
bool parse_frame_name(const std::string& name, std::size_t& k);

}  // namespace wetmix::io::layout
