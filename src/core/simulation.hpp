// The DEM step loop: velocity Verlet over particles and walls, a Verlet-skin
// neighbour list, contact history that survives rebuilds, parallel forces.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/mesh_wall.hpp"
#include "core/neighbor_list.hpp"
#include "core/pair_table.hpp"
#include "core/particles.hpp"
#include "core/walls.hpp"
#include "models/contact_batch.hpp"

namespace wetmix::core {

// The SIMD contact batch the pair loop uses: sixteen pairs, two AVX-512 registers a
// quantity, so that one half's square roots and divisions overlap the other's (3-5 %
// over eight, docs/performance.md session 21).
using PairBatch = models::ContactBatch<16>;

struct SimulationConfig {
  double dt = 1e-6;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  double skin = 0.0;  // Verlet skin (m); 0 picks 0.3 × smallest diameter at the first build
  int threads = 1;
  std::optional<Eigen::AlignedBox3d> domain;
  // What a particle that leaves the domain does: stop the run (InstabilityError),
  // or be removed at the next step and counted (EDEM's domain boundary,
  // LIGGGHTS's `thermo_modify lost ignore`).
  bool remove_outside = false;
  double max_speed = 200.0;  // m/s; faster means the run went unstable
  // Touching pairs of Hertz–Mindlin (+ type A or CDT rolling friction) go through
  // the SIMD batch (models/contact_batch.hpp) when every pair of the table is of
  // that kind; false keeps the one-contact-at-a-time path (tests, benchmarks).
  bool batched_contacts = true;
};

// A failed run: names the particle, the time and the likely cause.
struct InstabilityError : std::runtime_error {
  InstabilityError(const std::string& what, std::uint32_t id, double t)
      : std::runtime_error(what), particle_id(id), time(t) {}
  std::uint32_t particle_id;
  double time;
};

// Per particle a few wall-contact slots with their history, moved with the
// particle when the arrays are reordered.
struct WallSlot {
  std::int32_t wall = -1;
  Vec3 normal = Vec3::Zero();
  models::Effects::States state{};
};

// Force and torque (about the world origin) the particles exert on one wall.
// A cache line each: every part sums its own loads (ThreadBuffers::walls), and
// two parts' arrays never share a line.
struct alignas(64) WallLoad {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

// The rate at which the particles work on a wall with this load: for its rigid motion
// v(x) = v(0) + ω × x, Σ f·v(contact) = F·v(0) + ω·Σ x × f = F·v(0) + ω·τ (τ about the
// origin). Negative while the wall drives the particles.
inline double load_power(const WallLoad& load, const Wall& wall) {
  return load.force.dot(wall.velocity_at(Vec3::Zero())) + wall.angular_velocity().dot(load.torque);
}

// One wall's load after a step, with the power it took (load_power): what the frames
// (bodies/<name>/…) and the body_load analysis report.
struct WallLoadSample {
  Vec3 force;
  Vec3 torque;
  double power;
};

class Simulation {
 public:
  static constexpr int kWallSlots = 4;

  Simulation(std::vector<Material> materials, PairTable pairs, SimulationConfig config);

  ParticleStore& particles() { return store_; }
  const ParticleStore& particles() const { return store_; }
  const std::vector<Material>& materials() const { return materials_; }
  const PairTable& pair_table() const { return pairs_; }
  const SimulationConfig& config() const { return config_; }

  // The first step evaluates the forces of the initial state; a particle or wall
  // added after it takes part from the next step's evaluation (a poured grain is
  // placed without overlap, so its force until then is gravity alone, as in
  // LIGGGHTS's insertion). Re-evaluating everything at an addition would advance
  // every contact's tangential spring a second time for the same step.
  std::uint32_t add_particle(const Vec3& x, double radius, int material,
                             const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero());
  int add_wall(std::unique_ptr<Wall> wall);
  const std::vector<std::unique_ptr<Wall>>& walls() const { return walls_; }

  void step();
  // `steps` steps; the same result as as many step() calls, bit for bit, but each
  // step's closing half kick but the last is done in the next one's opening pass.
  void run(std::uint64_t steps);

  double time() const { return time_; }
  std::uint64_t step_count() const { return steps_; }
  double dt() const { return config_.dt; }
  std::uint64_t rebuild_count() const { return rebuilds_; }
  std::size_t pair_count() const { return list_.size(); }
  std::size_t contact_count() const;
  const std::vector<WallLoad>& wall_loads() const { return wall_loads_; }
  // Wall w's load of the last step; none before the first step (no force computed yet).
  std::optional<WallLoadSample> last_load(std::size_t w) const {
    if (steps_ == 0 || w >= wall_loads_.size()) return std::nullopt;
    const WallLoad& l = wall_loads_[w];
    return WallLoadSample{l.force, l.torque, load_power(l, *walls_[w])};
  }

  double kinetic_energy() const;  // translational + rotational
  // Particles removed for leaving the domain (remove_outside), per material.
  const std::vector<std::uint64_t>& removed_by_material() const { return removed_; }
  std::uint64_t removed_count() const;
  void set_removed(std::vector<std::uint64_t> removed);  // from a checkpoint
  // Current particle-step throughput bookkeeping lives in the app.

  // State needed to resume bit-identically (io/checkpoint writes and reads it).
  PairList& pair_list() { return list_; }
  std::vector<WallSlot>& wall_slots() { return slots_; }
  std::vector<Vec3>& reference_positions() { return reference_; }
  // After a checkpoint restored every array — particles (forces included:
  // recomputing them would advance the contact history twice), pair list with
  // history, wall slots, reference positions, and config().skin — continue at
  // (time, steps) exactly as the uninterrupted run would.
  void resume_at(double time, std::uint64_t steps);
  void set_skin(double skin) { config_.skin = skin; }
  // Whether the particle pairs go through the SIMD batch (SimulationConfig::batched_contacts
  // and a table the batch covers).
  bool contacts_batched() const { return batchable_; }
  // SimulationConfig::batched_contacts after construction (tests, benchmarks).
  void set_batched_contacts(bool on) {
    config_.batched_contacts = on;
    prepare_batch();
  }

 private:
  std::vector<Material> materials_;
  PairTable pairs_;
  SimulationConfig config_;
  ParticleStore store_;
  std::vector<std::unique_ptr<Wall>> walls_;
  // walls_[w] as a MeshWall, or null: the wall pass calls a mesh wall's (final)
  // methods directly, without the virtual calls that kept them from inlining.
  std::vector<MeshWall*> mesh_walls_;

  NeighborGrid grid_;
  PairList list_;
  HistoryCarrier carrier_;
  std::vector<Vec3> reference_;  // positions at the last rebuild
  // A rebuild's removal (index k kept index kept_[k]; empty when none was removed)
  // and the composed order the walls follow (renumber_walls).
  std::vector<std::uint32_t> kept_, wall_order_;
  // Per particle (x, y, z, R), written by the drift and after every reorder: the
  // pair loop's distance test reads one aligned 32-byte record per particle.
  std::vector<Eigen::Vector4d> spheres_;
  bool spheres_valid_ = false;
  // The drift zeroes force, torque and the rolling torques after their last use,
  // so the pair loop need not clear them again.
  bool forces_cleared_ = false;
  // Per particle kWallSlots slots, the used ones first (slot_count_), the rest
  // at their defaults; updated in place by wall_forces. slots_next_ and
  // slot_count_next_ are the scratch of the reorder at a rebuild.
  std::vector<WallSlot> slots_, slots_next_;
  std::vector<std::uint8_t> slot_count_, slot_count_next_;
  // Per particle, bit w: wall w said the particle cannot touch it (Wall::far_from)
  // in the wall's epoch wall_epochs_[w]; such walls are skipped (walls 0–31).
  std::vector<std::uint32_t> far_walls_;
  std::vector<std::uint64_t> wall_epochs_;
  // Per part, in its own index range of busy_, the grains with wall work at the
  // last force pass, in index order (busy_count_ of them): while no far claim has
  // expired and the indices stand (busy_valid_), no other grain can have any, so
  // the next pass walks this list instead of every grain (wall_pass_until). New
  // part ranges (partition_pairs, after every rebuild and resume) and expired
  // claims (expire_far_walls) clear busy_valid_.
  std::vector<std::uint32_t> busy_, busy_count_;
  bool busy_valid_ = false;
  bool list_valid_ = false;
  bool forces_ready_ = false;     // the initial state's forces are evaluated
  bool outside_pending_ = false;  // the drift moved a particle out (remove_outside)
  bool closing_pending_ = false;  // the last step's closing half kick is still to do
  // The last force pass also did the next step's kicks and drift (forces_and_kick's
  // fused pass, within run() only); drift_moved_ is what that drift found.
  bool drift_done_ = false, drift_moved_ = false;
  std::vector<std::uint64_t> removed_;  // per material

  // The work of one step split into `threads` parts: part t owns the particle
  // indices [first_index[t], first_index[t+1]) and the pairs
  // [first_pair[t], first_pair[t+1]), those whose lower index it owns (the
  // list is built in blocks of lower indices, in block order, and the parts own
  // whole blocks: PairList::kBlock, neighbor_list.hpp). A pair's
  // other particle may belong to a later part: that share goes to the part's
  // spill buffer over [first_index[t+1], spill_end[t]), added after the pair
  // and wall loops of all parts (one barrier) by the thread that kicks the
  // particle. No reduction over all particles, no write races. The split
  // equalises an estimate of the pair work (phase_one_costs).
  struct Partition {
    std::vector<std::uint32_t> first_index, spill_end;
    // Phase 2: thread t adds the spills and closes the kick of [kick_first[t],
    // kick_first[t+1]), equal counts of kicks plus spilled shares (split_kicks).
    std::vector<std::uint32_t> kick_first;
    std::vector<std::size_t> first_pair;
    // Per block of PairList::kBlock lower indices, its first pair (blocks + 1
    // entries; empty when the list is not in block order): the fused pass's cuts.
    std::vector<std::size_t> block_pair;
    // Per part, the first particle whose force is complete after its own part's
    // loops: [first_index[t], drift_first[t]) also receives earlier parts' spills.
    std::vector<std::uint32_t> drift_first;
    bool valid = false;
  };
  struct ThreadBuffers {
    std::vector<Vec3> force, torque, rolling;  // spill: index − first_index[t+1]
    std::vector<double> resistance;
    std::vector<WallLoad> walls;
  };
  Partition partition_;
  std::vector<double> phase_costs_;  // phase_one_costs, kept between rebuilds (no allocation)
  std::vector<ThreadBuffers> buffers_;
  // Per material pair (a × count + b) the batch's constants; batchable_ when
  // every pair is Hertz–Mindlin with at most type A or CDT rolling friction.
  std::vector<PairBatch::Constants> batch_constants_;
  // The same constants as lane tables, per constant its value for each material
  // pair (at most 16 of them: batch_tables_used_), so that the AVX-512 loop gives
  // eight lanes theirs with one permute instead of eight stores a lane.
  struct BatchTables {
    alignas(64) double value[8][16];
  };
  BatchTables batch_tables_{};
  bool batch_tables_used_ = false;
  bool batchable_ = false;
  // Whether any pair's rolling friction is CDT / type A (EPSD2 counts as type A):
  // the batch adds only the shares that can be non-zero (the others are ±0, which
  // leave every sum's bits as they are: no sum that starts at +0 becomes −0), and
  // the kicks read and clear only those arrays.
  bool batch_cdt_ = false, batch_type_a_ = false;
  std::vector<WallLoad> wall_loads_;

  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;
  double max_radius_ = 0.0, min_radius_ = 0.0;

  void count_used_slots();  // after a checkpoint restored slots_
  void refresh_spheres();
  void copy_references();  // reference_ = the positions, at a rebuild
  bool needs_rebuild() const;
  void rebuild();
  void remove_outside();  // drops the particles outside the domain; counts them
  // Moves the wall slots with their particles: new index k takes old order[k]
  // (order may be shorter than the particle count: the rest are dropped).
  void move_wall_slots(const std::vector<std::uint32_t>& order);
  void renumber_walls();  // Wall::renumber_particles after a rebuild's removal and sort
  void partition_pairs();
  void split_kicks();       // partition_.kick_first from the parts' spill ranges
  void phase_one_costs();   // per particle into phase_costs_, for partition_pairs
  void expire_far_walls();  // clears the bits of walls whose epoch changed
  // Forces at the current positions, then (h > 0) the closing half kick, or
  // (drift_h > 0) the fused pass: each particle's closing and next opening half
  // kick and its drift as soon as its force is complete (drift_done_); throws
  // InstabilityError when a particle's state went wrong.
  void forces_and_kick(double h, double drift_h = 0.0);
  // The tallies of a drift into moved (returned), outside_pending_; throws for
  // the lowest rejected particle.
  bool drift_outcome();
  // One step; with close false its closing half kick is left to the next step's
  // opening pass (closing_pending_).
  void advance(bool close);
  // The pending closing half kick with its check (throws InstabilityError), the
  // opening half kick and the drift; true when a particle moved beyond half the skin.
  bool kick_and_drift(double h);
  // What one thread's part of kick_and_drift found: a move beyond half the skin,
  // a grain out of the domain, the first grain the closing check rejected.
  struct DriftTally {
    static constexpr std::uint32_t kNone = ~std::uint32_t{0};
    bool moved = false, outside = false;
    std::uint32_t rejected = kNone;
    Vec3 position, velocity, omega;  // the rejected grain's state after the closing kick
  };
  std::vector<DriftTally> tallies_;  // per thread
  // Part `part`'s pairs and wall contacts, in segments of kSegment particles each
  // followed by the fused drift (drift_h > 0) of those whose force is complete
  // (512–2048 measured alike, 64 and 128 slower: docs/performance.md, session 25).
  void part_forces(int part, double drift_h, DriftTally* tally);
  static constexpr std::uint32_t kSegment = 1024;
  template <bool Close, bool Cdt, bool TypeA>
  void drift_range(std::uint32_t lo, std::uint32_t hi, double h, DriftTally& tally);
  void note_rejected(std::uint32_t i, DriftTally& tally) const;
  // drift_range with the pending closing kick, for the rolling terms of the table.
  void close_and_drift(std::uint32_t lo, std::uint32_t hi, double h, DriftTally& tally);
  // The particles [lo, hi) thread `thread` of `threads` kicks: the closing kick's
  // split (split_kicks) when it fits, else equal counts.
  std::array<std::uint32_t, 2> kick_range(int thread, int threads) const;
  void clear_own_forces(int part);
  void closing_kicks(int thread, int threads, double h, int& bad);  // the unfused phase 2
  void pair_forces(int part, std::size_t begin, std::size_t end);   // pairs [begin, end)
  // One particle's share of a pair: its own part writes the arrays, a later
  // part's particle goes to the part's spill buffer.
  template <bool Rolling = true, bool Resistance = true>
  void add_share(ThreadBuffers& b, std::uint32_t own_end, std::uint32_t i, const Vec3& f,
                 const Vec3& t, const Vec3& r, double m) {
    auto& s = store_;
    if (i < own_end) {
      s.force[i] += f, s.torque[i] += t;
      if constexpr (Rolling) s.rolling_torque[i] += r;
      if constexpr (Resistance) s.rolling_resistance[i] += m;
    } else {
      const std::uint32_t k = i - own_end;
      b.force[k] += f, b.torque[k] += t;
      if constexpr (Rolling) b.rolling[k] += r;
      if constexpr (Resistance) b.resistance[k] += m;
    }
  }
  // The same for tables whose every pair the SIMD batch covers (pair_batch.cpp).
  void pair_forces_batched(int part, std::size_t begin, std::size_t end);
  void prepare_batch();  // fills batch_constants_ and batchable_ from pairs_
  // The wall pass of a part walks its busy grains in index order, a segment at a
  // time: start_wall_pass, then wall_pass_until(hi) for the grains below hi; the
  // grains kept busy (WallCursor::kept) become busy_count_.
  struct WallCursor {
    std::uint32_t* list = nullptr;
    std::uint32_t count = 0, next = 0, kept = 0;
  };
  WallCursor start_wall_pass(int part);
  void wall_pass_until(int part, std::uint32_t hi, WallCursor& c);
  bool wall_busy(std::uint32_t i) const;
  // Asks for every cache line of i's used wall slots (i has at least one).
  void prefetch_slots(std::uint32_t i) const;
  void add_spills(std::uint32_t lo, std::uint32_t hi);  // into particles [lo, hi)
  // The contacts of particle i with the walls (at most kWallSlots); updates far_walls_.
  // Inline (contact_forces.cpp only): one call fewer per grain at a wall.
  inline int wall_hits(std::size_t i, WallHit* hits, int* hit_wall);
  static int matching_slot(const WallSlot* old_slots, int old_count, unsigned used, int wall,
                           const Vec3& normal);
  // One wall contact through Effects::evaluate: adds its force and load; true
  // when its slot is kept (touching or holding state).
  bool wall_contact(std::size_t i, const WallHit& hit, int wall, models::Effects::States& state,
                    WallLoad* loads);
  void wall_forces(std::size_t i, WallLoad* loads);
  inline void one_wall_contact(std::size_t i, const WallHit& hit, int wall, WallSlot* slots,
                               int old_count, WallLoad* loads);
  // The half kick of particle i (kick.hpp), reading the rolling terms the table makes.
  template <bool Cdt, bool TypeA>
  void kick(std::size_t i, double h);
  void stop_by_cdt(std::size_t i, double h, Vec3& w) const;     // CDT's guard on ω
  void stop_by_type_a(std::size_t i, double h, Vec3& w) const;  // type A's torque and guard
  // Calls f(cdt, type_a) with std::bool_constants for batch_cdt_ and batch_type_a_.
  template <typename F>
  void with_rolling_terms(F&& f) const {
    using Yes = std::true_type;
    using No = std::false_type;
    if (batch_cdt_)
      batch_type_a_ ? f(Yes{}, Yes{}) : f(Yes{}, No{});
    else
      batch_type_a_ ? f(No{}, Yes{}) : f(No{}, No{});
  }
  // The step's fast test before check_state (which names the particle): it fails for every
  // state check_state rejects — a NaN or an infinity fails the `<` tests, as does a norm
  // beyond 1e154 that no run reaches — with the limits read once per loop, inline and without
  // branches (an out-of-line call per particle was 6 % of a settled bed's step).
  struct StateFilter {
    double max_speed2;
    const Eigen::AlignedBox3d* domain;  // null unless leaving it stops the run
    bool ok(const Vec3& x, const Vec3& v, const Vec3& w) const {
      constexpr double inf = std::numeric_limits<double>::infinity();
      const bool finite_and_slow =
          (v.squaredNorm() <= max_speed2) & (w.squaredNorm() < inf) & (x.squaredNorm() < inf);
      return finite_and_slow && (!domain || domain->contains(x));
    }
  };
  StateFilter state_filter() const {
    const bool stops = config_.domain && !config_.remove_outside;
    return {config_.max_speed * config_.max_speed, stops ? &*config_.domain : nullptr};
  }
  // Particles [i, i + n), n ≤ 8, through the AVX-512 lanes (kick_lanes.hpp; defined on
  // such builds only). drift_lanes is drift_range's work for them: false, with nothing
  // written, when a closing kick leaves one rejected. kick_lanes is the closing kick of
  // forces_and_kick: false when one is rejected (written all the same).
  template <bool Close, bool Cdt, bool TypeA>
  bool drift_lanes(std::uint32_t i, int n, double h, const StateFilter& filter, bool& moved,
                   bool& outside);
  template <bool Cdt, bool TypeA>
  bool kick_lanes(std::uint32_t i, int n, double h, const StateFilter& filter);
  void check_state() const;
  // Why particle i's state x, v, ω stops the run (check_state's test), if it does.
  std::optional<InstabilityError> state_error(std::size_t i, const Vec3& x, const Vec3& v,
                                              const Vec3& w) const;
};

}  // namespace wetmix::core
