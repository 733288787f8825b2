#include "core/mesh_wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/closest_point.hpp"

namespace wetmix::core {

Eigen::AlignedBox3d transformed_bounds(const Eigen::AlignedBox3d& body,
                                       const geometry::Pose& pose) {
  Eigen::AlignedBox3d world;
  for (int k = 0; k < 8; ++k) {
    const auto corner = static_cast<Eigen::AlignedBox3d::CornerType>(k);
    world.extend(pose.apply(body.corner(corner)));
  }
  return world;
}

MeshWall::MeshWall(std::string name, int material, geometry::MeshScene scene,
                   geometry::MotionTimeline motion)
    : Wall(std::move(name), material),
      scene_(std::move(scene)),
      motion_(std::move(motion)),
      body_bounds_(scene_.bounds()) {
  body_centre_ = body_bounds_.center();
  // Twice the half-diagonal: every point a particle near the body can occupy.
  claim_radius_ = body_bounds_.diagonal().norm();
  update(0.0);
}

void MeshWall::update(double t) {
  pose_ = motion_.pose(t);
  twist_ = motion_.twist(t);
  world_bounds_ = transformed_bounds(body_bounds_, pose_);
  if (cache_skin_ > 0.0 && drift_since_epoch() > epoch_limit_) start_epoch();
}

void MeshWall::start_epoch() {
  ++epoch_;
  epoch_pose_ = pose_;
  const bool at_rest = twist_.angular.isZero(0.0) && twist_.linear_at_origin.isZero(0.0);
  epoch_limit_ = (at_rest ? kRestingDrift : 1.0) * cache_skin_;
}

// How far any body-frame point c with |c − body_centre_| ≤ claim_radius_ has
// moved between the epoch's pose and now, for a fixed world point: c ↦ Q c with
// Q = pose⁻¹ ∘ epoch pose = (Rq, tq), |Q c − c| ≤ ‖Rq − I‖₂ |c − c0| + |Q c0 − c0|;
// for a rotation ‖Rq − I‖₂ = 2 sin(θ/2) = ‖Rq − I‖_F / √2 (‖Rq − I‖_F² = 8 sin²(θ/2)).
double MeshWall::drift_since_epoch() const {
  const Eigen::Matrix3d rq = pose_.rotation.transpose() * epoch_pose_.rotation;
  const Vec3 moved = pose_.to_body(epoch_pose_.apply(body_centre_)) - body_centre_;
  const double spectral = (rq - Eigen::Matrix3d::Identity()).norm() / std::sqrt(2.0);
  return spectral * claim_radius_ + moved.norm();
}

int MeshWall::find(const Vec3& centre, double radius, double margin, WallHit* out, int max) const {
  // Per-thread scratch: find() runs concurrently and must not allocate per call.
  thread_local std::vector<geometry::SurfaceContact> contacts;
  if (max < 1) return 0;
  scene_.query(pose_.to_body(centre), radius + margin, contacts);
  return to_hits(contacts, out, max);
}

// Inline into find and find_for (a call per exact query otherwise).
[[gnu::always_inline]] inline int MeshWall::to_hits(std::vector<geometry::SurfaceContact>& contacts,
                                                    WallHit* out, int max) const {
  auto deeper = [](const geometry::SurfaceContact& a, const geometry::SurfaceContact& b) {
    return a.distance < b.distance;
  };
  const int kept = std::min<int>(max, static_cast<int>(contacts.size()));
  if (kept < static_cast<int>(contacts.size()))
    std::partial_sort(contacts.begin(), contacts.begin() + kept, contacts.end(), deeper);
  // Distances are invariant under the rigid map; points and normals go back
  // to the world (x_w = R x_b + t, geometry/motion.hpp).
  for (int h = 0; h < kept; ++h) {
    const geometry::SurfaceContact& c = contacts[h];
    out[h] = WallHit{pose_.rotation * c.normal, c.distance, pose_.apply(c.point)};
  }
  return kept;
}

void MeshWall::reset_particles(std::size_t particles, double skin) {
  cache_.assign(particles, TriangleCache{});
  cache_skin_ = skin;
  cache_slack_ = 4.0 * scene_.length_tolerance();
  start_epoch();
}

void MeshWall::renumber_particles(const ParticleRenumbering& r) {
  const bool at_rest = twist_.angular.isZero(0.0) && twist_.linear_at_origin.isZero(0.0);
  const bool limit_outdated = at_rest && epoch_limit_ > kRestingDrift * cache_skin_;
  if (r.skin != cache_skin_ || !cache_enabled_ || limit_outdated) {
    // A body come to rest starts an epoch at its tighter limit, as reset does.
    reset_particles(r.positions.size(), r.skin);
    return;
  }
  renumbered_.resize(r.order.size());
  const auto n = static_cast<std::ptrdiff_t>(r.order.size());
  // Each k is written by one thread (far_bits too: the walls take turns).
#pragma omp parallel for num_threads(r.threads) schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    TriangleCache cache = r.order[k] < cache_.size() ? cache_[r.order[k]] : TriangleCache{};
    if (cache.far) {
      if (cache.epoch == epoch_ && keeps_far_claim(cache, r.positions[k], r.radii[k] + r.margin))
        r.far_bits[k] |= r.bit;
      else
        cache = TriangleCache{};
    }
    renumbered_[k] = cache;
  }
  cache_.swap(renumbered_);
}

// A far claim made at a gathering (body-frame centre c_g) holds through the next
// list when the new reference, in the body frame now (c_r = P_r⁻¹x_r), lies within
// half a skin of c_g. Later, at x (within half a skin of x_r, the Verlet rule) and
// pose P, both poses in the epoch: |P⁻¹x − P_r⁻¹x_r| ≤ |x − x_r| + |P⁻¹x_r − P_r⁻¹x_r|
// ≤ skin/2 + 2 epoch_limit_ (drift_since_epoch), so |c − c_g| ≤ skin + 2 epoch_limit_
// = far_skins(), the reach gather proved empty. The slack covers the round-off of
// the distance. The cache must also reach as far as gather's for this particle's
// search: a cache never answers for a larger grain than it was gathered for
// (find_for's own test ensures that for its other answers).
bool MeshWall::keeps_far_claim(const TriangleCache& cache, const Vec3& reference,
                               double search) const {
  if (cache.reach < search + cache_slack_ + far_skins()) return false;
  const double moved = (pose_.to_body(reference) - cache.centre).norm();
  return moved + cache_slack_ <= 0.5 * cache_skin_;
}

// A cache holds the triangles within search + slack + one skin of its centre,
// as find_for's test requires. An empty one is made `far` when no triangle lies
// even within far_skins() beyond the search (then its reach is that): at the gathering,
// centre c_g (body frame, pose P_g, world point x_g); later, at x and pose P,
// |c − c_g| ≤ |x − x_g| + |P⁻¹x_g − P_g⁻¹x_g|. The first term is ≤ one skin
// (both within half a skin of the positions at the list rebuild; a claim passes
// a rebuild only on keeps_far_claim's condition); the second ≤ 2 epoch_limit_
// (P_g and P each within the epoch's limit of its pose, drift_since_epoch, for
// c_g and points a skin from it within claim_radius_). So no triangle comes
// within `search` while the epoch lasts.
void MeshWall::gather(TriangleCache& cache, const Vec3& centre_body, double search) const {
  thread_local std::vector<std::uint32_t> near;
  const double reach = search + cache_slack_ + cache_skin_;
  const double far_reach = search + cache_slack_ + far_skins();
  const double claimable = claim_radius_ - kReachSkins * cache_skin_;
  const bool may_claim =
      claimable > 0.0 && (centre_body - body_centre_).squaredNorm() < claimable * claimable;
  // Most particles are far: ask the wider question first, the cache's only if needed.
  if (may_claim) scene_.triangles_near(centre_body, far_reach, near);
  cache.far = may_claim && near.empty();
  if (!cache.far) scene_.triangles_near(centre_body, reach, near);
  cache.centre = centre_body;
  cache.reach = cache.far ? far_reach : reach;
  cache.overflow = near.size() > cache.triangles.size();
  cache.count = static_cast<std::uint16_t>(cache.overflow ? 0 : near.size());
  std::copy_n(near.begin(), cache.count, cache.triangles.begin());
  cache.epoch = epoch_;
  cache.nearest = nearest_cached(cache);
  cache.bound_centre = centre_body;
}

double MeshWall::nearest_cached(const TriangleCache& cache) const {
  const geometry::TriangleMesh& mesh = scene_.mesh();
  double nearest2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < cache.count; ++k) {
    const geometry::Triangle& t = mesh.triangles[cache.triangles[k]];
    const Vec3 p = geometry::closest_point_on_triangle(cache.centre, mesh.vertices[t[0]],
                                                       mesh.vertices[t[1]], mesh.vertices[t[2]])
                       .point;
    nearest2 = std::min(nearest2, (p - cache.centre).squaredNorm());
  }
  return std::sqrt(nearest2);
}

// The body's points move, in the world, as far as body-frame points do for a
// fixed world point (|P⁻¹P_e y − y| is symmetric in the two poses): within an
// epoch ≤ 2 epoch_limit_ between any two poses, the particle ≤ one skin, so a sphere
// far_skins() beyond the box cannot come within `reach` while it lasts.
bool MeshWall::far_outside(const Vec3& centre, double reach) const {
  if (cache_skin_ <= 0.0 || !cache_enabled_) return false;
  const double clear = reach + cache_slack_ + far_skins();
  return world_bounds_.squaredExteriorDistance(centre) > clear * clear;
}

int MeshWall::find_for(std::size_t particle, const Vec3& centre, double radius, double margin,
                       WallHit* out, int max) {
  if (!cache_enabled_ || particle >= cache_.size() || cache_skin_ <= 0.0)
    return find(centre, radius, margin, out, max);
  if (max < 1) return 0;
  const Vec3 c = pose_.to_body(centre);
  const double search = radius + margin;
  TriangleCache& cache = cache_[particle];
  // Every triangle within `search` of c lies within |c − c0| + search of the
  // gathering centre c0 (triangle inequality), so it is in the cache while
  // |c − c0| stays below reach − search; the slack absorbs round-off.
  const double allowed = cache.reach - search - cache_slack_;
  // A far cache of an earlier epoch is gathered again, so that far_from() may
  // answer for the new one.
  if (cache.reach < 0.0 || allowed < 0.0 || (c - cache.centre).squaredNorm() > allowed * allowed ||
      (cache.far && cache.epoch != epoch_))
    gather(cache, c, search);
  if (cache.count == 0 && !cache.overflow) return 0;  // nothing within reach: most particles
  // Every cached triangle is at least nearest − |c − b| from c (b the bound's
  // centre, triangle inequality): none within `search` while |c − b| < nearest −
  // search (the slack covers the round-off of the exact test), so grains near a
  // wall but not touching it skip that test.
  const double clear = cache.nearest - search - cache_slack_;
  if (!cache.overflow && clear > 0.0 && (c - cache.bound_centre).squaredNorm() < clear * clear)
    return 0;
  thread_local std::vector<geometry::SurfaceContact> contacts;
  if (cache.overflow) {
    scene_.query(c, search, contacts);
  } else {
    scene_.query_among(c, search, cache.triangles.data(), cache.count, contacts, &cache.nearest);
    cache.bound_centre = c;  // the bound from here: the distances just computed
  }
  return to_hits(contacts, out, max);
}

}  // namespace wetmix::core
