#include "app/run_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "analysis/input_error.hpp"
#include "app/analyses.hpp"
#include "app/build_run.hpp"
#include "app/effect_schema.hpp"
#include "app/run_outputs.hpp"
#include "case/effect_schema.hpp"
#include "geometry/errors.hpp"
#include "io/io_error.hpp"

namespace wetmix::app {

namespace {

volatile std::sig_atomic_t g_signal = 0;
void on_signal(int sig) {
  g_signal = sig;
}

using Clock = std::chrono::steady_clock;

std::string hms(double s) {
  const auto t = static_cast<long>(s);
  return t >= 3600 ? fmt::format("{}h{:02}m", t / 3600, t / 60 % 60)
                   : fmt::format("{}m{:02}s", t / 60, t % 60);
}

struct Progress {
  Clock::time_point start = Clock::now(), last = start;
  std::uint64_t last_steps = 0;
  bool quiet;
  void update(const core::Simulation& sim, double duration) {
    const auto now = Clock::now();
    if (quiet || now - last < std::chrono::seconds(2)) return;
    const double dt_wall = std::chrono::duration<double>(now - last).count();
    const double rate = (sim.step_count() - last_steps) / dt_wall;
    const double left = (duration - sim.time()) / sim.dt() / std::max(rate, 1e-9);
    const std::string removed =
        sim.removed_count() ? fmt::format(" ({} removed)", sim.removed_count()) : "";
    std::fprintf(stderr,
                 "t = %.4f / %.4f s  %8.0f steps/s  %zu particles%s  %zu contacts  left %s\n",
                 sim.time(), duration, rate, sim.particles().size(), removed.c_str(),
                 sim.contact_count(), hms(left).c_str());
    last = now;
    last_steps = sim.step_count();
  }
};

// Whether a frame is due after the step that ends at time t as step number `steps`.
bool frame_due(const casefile::CaseSpec& spec, double t, std::uint64_t steps, double dt,
               const RunState& st) {
  if (spec.output.every_steps) return steps >= st.next_output_step;
  return t + 0.5 * dt >= st.next_output;
}

void advance_frame_clock(const casefile::CaseSpec& spec, const core::Simulation& sim,
                         RunState& st) {
  ++st.frame;
  st.last_frame_step = sim.step_count();
  if (spec.output.every_steps)
    st.next_output_step = sim.step_count() + spec.output.every_steps->value;
  else
    st.next_output += spec.output.every ? spec.output.every->value : spec.simulation.duration.value;
}

// Periodic checkpoints fall on multiples of output.checkpoint_every, so a resumed run (restored
// at one of them) keeps the schedule with no state of its own. A killed run (SIGKILL, a lost
// machine) resumes from the last one; the frame file drops the frames written after it.
// The first multiple of checkpoint_every after the step that ends at time t (0 without).
double checkpoint_after(const casefile::CaseSpec& spec, double t, double dt) {
  if (!spec.output.checkpoint_every) return 0.0;
  const double every = spec.output.checkpoint_every->value;
  return (std::floor((t + 0.5 * dt) / every) + 1.0) * every;
}

// Whether a periodic checkpoint is due after the step that ends at time t; moves `next` on.
bool checkpoint_due(const casefile::CaseSpec& spec, double t, double dt, double& next) {
  if (!spec.output.checkpoint_every || t + 0.5 * dt < next) return false;
  next = checkpoint_after(spec, t, dt);
  return true;
}

bool settled(const casefile::CaseSpec& spec, const core::Simulation& sim) {
  const auto& s = spec.simulation.settle;
  if (!s || sim.time() < s->after.value || sim.particles().size() == 0) return false;
  return sim.kinetic_energy() / sim.particles().size() < s->kinetic_energy_per_particle.value;
}

// `wall` is the total wall time (resumed runs included), `own_wall` this process's.
nlohmann::json summary_of(const core::Simulation& sim, const RunSetup& setup, const RunState& st,
                          double wall, double own_wall, nlohmann::json analyses,
                          const std::string& status) {
  nlohmann::json j = std::move(analyses);
  j["status"] = status;
  j["time"] = sim.time();
  j["steps"] = sim.step_count();
  j["dt"] = sim.dt();
  j["rayleigh_time"] = setup.rayleigh_time;
  j["particles"] = sim.particles().size();
  j["particles_removed"] = sim.removed_count();
  nlohmann::json removed = nlohmann::json::object();
  for (std::size_t m = 0; m < sim.materials().size(); ++m)
    removed[sim.materials()[m].name] = sim.removed_by_material()[m];
  j["particles_removed_by_material"] = removed;
  j["wall_time_s"] = wall;
  const double steps = static_cast<double>(sim.step_count() - st.steps_at_start);
  j["particle_steps_per_s"] = own_wall > 0 ? steps * sim.particles().size() / own_wall : 0.0;
  j["warnings"] = setup.warnings;
  j["derived"] = setup.notes;
  j["kinetic_energy_J"] = sim.kinetic_energy();
  return j;
}

// Wall time of the run: `before` from earlier processes (resumed runs), `own` of this one.
struct WallClock {
  double before = 0.0;
  Clock::time_point start = Clock::now();
  double own() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  double total() const { return before + own(); }
};

// What the step loop writes to besides the simulation.
struct RunContext {
  const casefile::CaseSpec& spec;
  RunSetup& setup;
  RunOutputs& out;
  RunState& st;
  AnalysisRunner& analyses;
  WallClock clock;
};

// The run state as a checkpoint carries it: this moment's fills, series and wall time.
RunState state_now(const RunContext& c) {
  RunState s = c.st;
  s.fill_progress = c.setup.fills->progress();
  s.analysis_series = c.analyses.series();
  s.wall_seconds = c.clock.total();
  return s;
}

// The last checkpoint of this process (the run ends, fails or is stopped).
void write_checkpoint(RunContext& c) {
  c.st = state_now(c);
  c.out.checkpoint(*c.setup.sim, c.st);
}

// How many steps the simulation can take before the run has something else to do: a fill
// due, a frame, a checkpoint, the settle test, the end; at most kChunk (the signal and the
// progress line wait for the chunk). Exact: it adds dt to the time as Simulation::step does.
// Simulation::run then fuses each step's closing half kick with the next one's opening kick.
std::uint64_t steps_to_event(const RunContext& c, const core::Simulation& sim,
                             double next_checkpoint) {
  constexpr std::uint64_t kChunk = 256;  // ~0.5 s of wall time for the full mixer on 1 core
  const auto& spec = c.spec;
  const auto& settle = spec.simulation.settle;
  const double dt = sim.dt(), end = spec.simulation.duration.value - 0.5 * dt;
  double t = sim.time();
  std::uint64_t steps = sim.step_count();
  for (std::uint64_t k = 1; k < kChunk; ++k) {
    t += dt;
    ++steps;
    const bool due = frame_due(spec, t, steps, dt, c.st) ||
                     checkpoint_due(spec, t, dt, next_checkpoint) || !(t < end) ||
                     (settle && t >= settle->after.value) || c.setup.fills->due(t);
    if (due) return k;
  }
  return kChunk;
}

// Steps to the end of the case, a signal or the settle, with the fills, frames, periodic
// checkpoints and progress due after each step; "completed" or "settled" (a signal leaves
// g_signal set). Throws core::InstabilityError.
std::string step_to_end(RunContext& c, bool quiet) {
  auto& sim = *c.setup.sim;
  const double duration = c.spec.simulation.duration.value;
  Progress progress;
  progress.quiet = quiet;
  progress.last_steps = sim.step_count();
  // Periodic checkpoints fall on the multiples after the first step's end.
  double next_checkpoint = checkpoint_after(c.spec, sim.time() + sim.dt(), sim.dt());
  while (sim.time() < duration - 0.5 * sim.dt()) {
    if (!c.setup.fills->done()) c.setup.fills->insert_due(sim, sim.time(), c.spec);
    sim.run(steps_to_event(c, sim, next_checkpoint));
    if (frame_due(c.spec, sim.time(), sim.step_count(), sim.dt(), c.st)) {
      c.out.frame(sim, c.st.frame);
      c.analyses.on_frame(sim.time(), sim);
      advance_frame_clock(c.spec, sim, c.st);
    }
    if (checkpoint_due(c.spec, sim.time(), sim.dt(), next_checkpoint))
      c.out.checkpoint(sim, state_now(c));
    progress.update(sim, duration);
    if (g_signal) break;
    if (c.setup.fills->done() && settled(c.spec, sim)) return "settled";
  }
  return "completed";
}

// The final state is always a frame (unless the last step just wrote one); then the
// analyses, the last checkpoint and summary.json.
int finish_run(RunContext& c, const std::string& status) {
  auto& sim = *c.setup.sim;
  const bool frame_written = c.st.frame > 0 && c.st.last_frame_step == sim.step_count();
  if (!frame_written) {
    c.out.frame(sim, c.st.frame);
    ++c.st.frame;
    c.st.last_frame_step = sim.step_count();  // a resume of this finished run adds no frame
  }
  nlohmann::json results = c.analyses.finish(sim.time(), sim, !frame_written);
  write_checkpoint(c);
  c.out.summary(
      summary_of(sim, c.setup, c.st, c.st.wall_seconds, c.clock.own(), std::move(results), status));
  c.out.close();
  return 0;
}

int run_loop(const casefile::CaseSpec& spec, RunSetup& setup, RunOutputs& out, RunState& st,
             AnalysisRunner& analyses, bool quiet) {
  RunContext c{spec, setup, out, st, analyses, WallClock{st.wall_seconds}};
  std::string status;
  try {
    status = step_to_end(c, quiet);
  } catch (const core::InstabilityError& e) {
    write_checkpoint(c);
    out.summary(summary_of(*setup.sim, setup, st, c.clock.total(), c.clock.own(),
                           nlohmann::json::object(), "failed"));
    out.close();
    std::fprintf(stderr, "wetmix: run failed: %s; checkpoint written to %s\n", e.what(),
                 (out.directory() / "checkpoint.h5").c_str());
    return 1;
  }
  if (g_signal) {
    write_checkpoint(c);
    out.close();
    std::fprintf(stderr, "wetmix: stopped by signal %d at t = %.6g s; resume with --resume\n",
                 static_cast<int>(g_signal), setup.sim->time());
    return 128 + g_signal;
  }
  return finish_run(c, status);
}

}  // namespace

int run_case(const RunOptions& opt) {
  try {
    const casefile::CaseSpec spec =
        casefile::load_case(opt.case_file, opt.overrides, effect_schema());
    RunSetup setup = build_run(spec, opt.threads, !opt.resume);
    for (const auto& w : setup.warnings) std::fprintf(stderr, "wetmix: warning: %s\n", w.c_str());
    if (!opt.quiet)
      for (const auto& n : setup.notes) std::fprintf(stderr, "wetmix: %s\n", n.c_str());
    AnalysisRunner analyses(spec);
    const auto dir = opt.output ? *opt.output : std::filesystem::path(spec.output.directory.value);
    // Before the first frame is written: a signal that comes once the outputs exist must end in
    // a checkpoint, not in the default action (the step loop checks it after every step).
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    RunOutputs out(spec, dir, setup);
    RunState st;
    if (opt.resume) {
      if (!out.resume(*setup.sim, st)) {
        std::fprintf(stderr, "wetmix: %s: no checkpoint to resume from\n",
                     (dir / "checkpoint.h5").c_str());
        return 2;
      }
      setup.fills->restore(st.fill_progress);
      analyses.restore_series(st.analysis_series);
      st.steps_at_start = setup.sim->step_count();
    } else {
      setup.fills->insert_due(*setup.sim, 0.0, spec);
      out.frame(*setup.sim, st.frame);
      analyses.on_frame(0.0, *setup.sim);
      advance_frame_clock(spec, *setup.sim, st);
    }
    return run_loop(spec, setup, out, st, analyses, opt.quiet);
  } catch (const casefile::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}

}  // namespace wetmix::app
