// Walls: anything a particle can touch that is not a particle. A wall reports
// the contacts of one sphere; the core computes the forces with the same effects
// as for particle pairs (R* = R_p, m* = m_p, physics.md §1).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wetmix::core {

using Vec3 = Eigen::Vector3d;

struct WallHit {
  Vec3 normal;      // unit, from the wall towards the sphere centre
  double distance;  // centre to surface; overlap = R − distance
  Vec3 point;       // closest point on the wall (world frame)
};

// A list rebuild's renumbering, for the walls: new index k was old index
// order[k] (at least the old count for a particle added since), now at
// positions[k] (the new list's reference) with radii[k]; find_for's margin, the
// skin, where to note the far claims that stand (`bit` in far_bits[k]), threads.
struct ParticleRenumbering {
  const std::vector<std::uint32_t>& order;
  const std::vector<Vec3>& positions;
  const std::vector<double>& radii;
  double margin, skin;
  std::uint32_t* far_bits;
  std::uint32_t bit;
  int threads;  // the walls may share the work out
};

class Wall {
 public:
  Wall(std::string name, int material) : name_(std::move(name)), material_(material) {}
  virtual ~Wall() = default;

  // Moves the wall to its pose at time t (called once per step, before queries).
  virtual void update(double) {}
  // Contacts of the sphere (centre, radius) within radius + margin; writes at
  // most `max` hits and returns how many. Called concurrently from threads.
  virtual int find(const Vec3& centre, double radius, double margin, WallHit* out,
                   int max) const = 0;
  // Wall velocity at a world point and its angular velocity (v + ω × r).
  virtual Vec3 velocity_at(const Vec3&) const { return Vec3::Zero(); }
  virtual Vec3 angular_velocity() const { return Vec3::Zero(); }
  // A bounding box beyond which no particle can touch (broad phase).
  virtual bool may_touch(const Vec3&, double) const { return true; }
  // find() for particle index `particle`, which a wall may use to keep state
  // per particle (MeshWall caches the triangles near it); the answer is the
  // same as find()'s. Called concurrently for distinct particles.
  virtual int find_for(std::size_t /*particle*/, const Vec3& centre, double radius, double margin,
                       WallHit* out, int max) {
    return find(centre, radius, margin, out, max);
  }
  // Particle indices changed (the arrays were reordered or grew): forget what
  // find_for kept. `particles` is the new count, `skin` the Verlet skin.
  virtual void reset_particles(std::size_t /*particles*/, double /*skin*/) {}
  // At a list rebuild (ParticleRenumbering): a wall may keep what find_for learnt
  // and sets the bit where a far claim still stands for the new list (far_from()'s
  // conditions, measured from the new reference); by default it starts afresh.
  virtual void renumber_particles(const ParticleRenumbering& r) {
    reset_particles(r.positions.size(), r.skin);
  }
  // True when the last find_for() for `particle` showed that it cannot touch the
  // wall while epoch() keeps its value and the particle stays within half the
  // skin of where it was at the last list rebuild (the Verlet list's own rule):
  // the caller may then skip the particle for this wall until the next rebuild.
  virtual bool far_from(std::size_t /*particle*/) const { return false; }
  // Changes whenever earlier far_from() answers expire (the wall moved too far).
  virtual std::uint64_t epoch() const { return 0; }
  // For a sphere may_touch() rejected: true when it cannot touch the wall under
  // far_from()'s conditions either (the caller may then skip it the same way).
  virtual bool far_outside(const Vec3& /*centre*/, double /*reach*/) const { return false; }

  const std::string& name() const { return name_; }
  int material() const { return material_; }

 private:
  std::string name_;
  int material_;
};

// An infinite analytic plane through `point` with unit `normal` (towards the
// particles); the particles' side is where (x − point)·n > 0.
// Grains well in front of it are skipped while they stay so (far_outside): a
// floor under a mixer is otherwise asked about every grain at every step.
class PlaneWall final : public Wall {
 public:
  PlaneWall(std::string name, int material, const Vec3& point, const Vec3& normal,
            const Vec3& velocity = Vec3::Zero());
  void update(double t) override;
  int find(const Vec3& centre, double radius, double margin, WallHit* out, int max) const override;
  Vec3 velocity_at(const Vec3&) const override { return velocity_; }
  // |signed distance| < reach: find() can report a contact only then.
  bool may_touch(const Vec3& centre, double reach) const override;
  void reset_particles(std::size_t particles, double skin) override;
  std::uint64_t epoch() const override { return epoch_; }
  // In front by more than reach + kReachSkins skins (proof in walls.cpp).
  bool far_outside(const Vec3& centre, double reach) const override;

  static constexpr double kReachSkins = 3.0;

 private:
  Vec3 origin_, point_, normal_, velocity_;
  double skin_ = 0.0;
  std::uint64_t epoch_ = 0;
  Vec3 epoch_point_ = Vec3::Zero();  // point_ when the epoch began

  double signed_distance(const Vec3& c) const { return (c - point_).dot(normal_); }
};

}  // namespace wetmix::core
