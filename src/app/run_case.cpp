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

bool frame_due(const casefile::CaseSpec& spec, const core::Simulation& sim, const RunState& st) {
  if (spec.output.every_steps) return sim.step_count() >= st.next_output_step;
  return sim.time() + 0.5 * sim.dt() >= st.next_output;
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
bool checkpoint_due(const casefile::CaseSpec& spec, const core::Simulation& sim,
                    double& next_checkpoint) {
  if (!spec.output.checkpoint_every) return false;
  const double every = spec.output.checkpoint_every->value;
  const double t = sim.time() + 0.5 * sim.dt();
  if (next_checkpoint <= 0.0) next_checkpoint = (std::floor(t / every) + 1.0) * every;
  if (t < next_checkpoint) return false;
  next_checkpoint = (std::floor(t / every) + 1.0) * every;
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

int run_loop(const casefile::CaseSpec& spec, RunSetup& setup, RunOutputs& out, RunState& st,
             AnalysisRunner& analyses, bool quiet) {
  auto& sim = *setup.sim;
  const double duration = spec.simulation.duration.value;
  Progress progress;
  progress.quiet = quiet;
  progress.last_steps = sim.step_count();
  const double wall_before = st.wall_seconds;
  const auto own_wall = [&] {
    return std::chrono::duration<double>(Clock::now() - progress.start).count();
  };
  const auto wall = [&] { return wall_before + own_wall(); };
  std::string status = "completed";
  double next_checkpoint = 0.0;
  try {
    while (sim.time() < duration - 0.5 * sim.dt()) {
      if (!setup.fills->done()) setup.fills->insert_due(sim, sim.time(), spec);
      sim.step();
      if (frame_due(spec, sim, st)) {
        out.frame(sim, st.frame);
        analyses.on_frame(sim.time(), sim.particles());
        advance_frame_clock(spec, sim, st);
      }
      if (checkpoint_due(spec, sim, next_checkpoint)) {
        RunState saved = st;
        saved.fill_progress = setup.fills->progress();
        saved.analysis_series = analyses.series();
        saved.wall_seconds = wall();
        out.checkpoint(sim, saved);
      }
      progress.update(sim, duration);
      if (g_signal) break;
      if (setup.fills->done() && settled(spec, sim)) {
        status = "settled";
        break;
      }
    }
  } catch (const core::InstabilityError& e) {
    st.fill_progress = setup.fills->progress();
    st.analysis_series = analyses.series();
    out.checkpoint(sim, st);
    out.summary(summary_of(sim, setup, st, wall(), own_wall(), nlohmann::json::object(), "failed"));
    out.close();
    std::fprintf(stderr, "wetmix: run failed: %s; checkpoint written to %s\n", e.what(),
                 (out.directory() / "checkpoint.h5").c_str());
    return 1;
  }
  st.fill_progress = setup.fills->progress();
  if (g_signal) {
    st.analysis_series = analyses.series();
    st.wall_seconds = wall();
    out.checkpoint(sim, st);
    out.close();
    std::fprintf(stderr, "wetmix: stopped by signal %d at t = %.6g s; resume with --resume\n",
                 static_cast<int>(g_signal), sim.time());
    return 128 + g_signal;
  }
  // The final state is always a frame (unless the last step just wrote one).
  const bool frame_written = st.frame > 0 && st.last_frame_step == sim.step_count();
  if (!frame_written) {
    out.frame(sim, st.frame);
    ++st.frame;
    st.last_frame_step = sim.step_count();  // a resume of this finished run adds no frame
  }
  nlohmann::json results = analyses.finish(sim.time(), sim.particles(), !frame_written);
  st.analysis_series = analyses.series();
  st.wall_seconds = wall();
  out.checkpoint(sim, st);
  out.summary(summary_of(sim, setup, st, st.wall_seconds, own_wall(), std::move(results), status));
  out.close();
  return 0;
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
    // a checkpoint, not in the default action (run_loop checks it before its first step).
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
      analyses.on_frame(0.0, setup.sim->particles());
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
