#pragma once
// Moisture -> cohesion energy density k of the linear cohesion model, paper eq. 10: F = k A, so
// k = F_bridge / A(δ_ref). Which contact area A and which reference overlap δ_ref (or gap at which
// the bridge force is taken) are explicit, because the paper states neither (docs/moisture.md).

#include "moisture/bridge_volume.hpp"
#include "moisture/capillary_force.hpp"
#include "moisture/liquid.hpp"

namespace wetmix::moisture {

// The contact-area definition of the cohesion model k is meant for (physics.md §3):
enum class CohesionArea {
  edem_v2,     // A = π R* δ        (EDEM Linear Cohesion V2, inferred Hertz contact radius)
  sjkr,        // A = 2 π R* δ      (LIGGGHTS cohesion sjkr, small-overlap limit of the lens area)
  sjkr2,       // A = 4 π R* δ      (LIGGGHTS cohesion sjkr2; 2 π R δ against a wall)
  bridge_neck  // A = sqrt(2 π V R) (neck of a pendular bridge at contact, R of paper eq. 9;
               //                    toroidal small-angle geometry, docs/moisture.md §3)
};

struct CohesionConvention {
  CohesionArea area = CohesionArea::edem_v2;
  double reference_overlap = 0.0;  // δ_ref (m) for the linear areas; unused by bridge_neck
  double reference_gap = 0.0;      // full surface gap (m) where F_bridge is taken; 0 = contact
};

// R* = R1 R2 / (R1 + R2) (paper eq. 4); radius_2 = +infinity (a flat wall) gives R1, and then the
// areas are the wall forms of physics.md §3 (V2: π R δ, sjkr and sjkr2: 2π R δ).
double effective_radius(double radius_1, double radius_2);

// A of the convention at overlap δ for a bridge of volume V (V only used by bridge_neck).
double cohesion_contact_area(CohesionArea area, double radius_1, double radius_2, double overlap,
                             double bridge_volume);

// Paper eq. 10 solved for k: k = F / A.
double cohesion_energy_density(double force, double area);

// k for the pair (a, b): V from bridge_volume(), F = capillary_force(reference_gap, V, ...) and
// A = cohesion_contact_area(convention.area, ..., reference_overlap, V). Dry pairs give 0; a
// reference gap at or beyond the model's rupture distance throws.
double cohesion_energy_density(const WetGrain& a, const WetGrain& b, const Liquid& liquid,
                               const CapillaryModel& model, const CohesionConvention& convention);

// Linear cohesion force F = k A(δ) at overlap δ (paper eq. 10).
double linear_cohesion_force(double cohesion_energy_density, CohesionArea area, double radius_1,
                             double radius_2, double overlap, double bridge_volume);

// Overlap of a Hertz contact carrying normal load F: paper eq. 1 inverted,
// δ = (3 F / (4 E* sqrt(R*)))^(2/3).
double hertz_overlap_under_load(double load, double effective_modulus, double effective_radius);

}  // namespace wetmix::moisture
