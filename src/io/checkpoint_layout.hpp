#pragma once
// Names inside checkpoint.h5 and the contact-history layout check shared by
// its writer and reader (docs/outputs.md lists them).

#include <string>

namespace wetmix::io::checkpoint_layout {

inline constexpr const char* kParticles = "particles";
inline constexpr const char* kPairs = "pairs";
inline constexpr const char* kWalls = "walls";
inline constexpr const char* kRun = "run";

// "hertz_mindlin(f8 f8 f8) linear_cohesion() …": every effect of the registry in
// order with the leaves of its State; any change to a State changes it.
std::string history_signature();
// sizeof(models::Effects::States) and the packed bytes per state.
std::size_t history_sizeof();
std::size_t history_packed_size();

}  // namespace wetmix::io::checkpoint_layout
