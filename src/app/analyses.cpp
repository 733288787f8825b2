#include "app/analyses.hpp"

#include <cmath>
#include <stdexcept>

#include "analysis/body_load.hpp"
#include "analysis/input_error.hpp"
#include "analysis/options_json.hpp"

namespace wetmix::app {

using casefile::Value;

nlohmann::json to_json(const Value& v) {
  switch (v.kind) {
    case Value::Kind::boolean:
      return v.boolean;
    case Value::Kind::integer:
      return v.integer;
    case Value::Kind::real:
      return v.real;
    case Value::Kind::string:
      return v.text;
    case Value::Kind::array: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& item : v.items) a.push_back(to_json(item));
      return a;
    }
    case Value::Kind::table: {
      nlohmann::json t = nlohmann::json::object();
      for (const auto& f : v.fields) t[f.key] = to_json(f.value);
      return t;
    }
  }
  return nullptr;
}

AnalysisRunner::AnalysisRunner(const casefile::CaseSpec& spec) : spec_(spec) {
  for (const auto& m : spec.materials) material_names_.push_back(m.name.value);
  for (const auto& a : spec.analyses) {
    Entry e{a.type.value, a.name.value, a.at.value == casefile::AnalysisAt::every_frame,
            nlohmann::json::object(), a.line};
    for (const auto& [key, value] : a.options) e.options[key] = to_json(value);
    try {  // parse once to report bad options before the run starts
      switch (e.type) {
        case casefile::AnalysisType::angle_of_repose:
          analysis::angle_of_repose_options(e.options, material_names_);
          break;
        case casefile::AnalysisType::sampler_smh:
          analysis::sampler_options(e.options, material_names_);
          break;
        case casefile::AnalysisType::mixing_index:
          analysis::mixing_index_options(e.options, material_names_);
          break;
        case casefile::AnalysisType::kinetic_energy:
          analysis::kinetic_energy_options(e.options);
          break;
        case casefile::AnalysisType::body_load:
          analysis::body_load_options(e.options);
          e.every_frame = true;
          break;
      }
    } catch (const analysis::InputError& err) {
      throw spec.error_at(a.line, "analysis[" + e.name + "]." + err.key(), err.message());
    }
    entries_.push_back(std::move(e));
  }
}

nlohmann::json AnalysisRunner::evaluate(const Entry& e, const core::Simulation& sim) const {
  const core::ParticleStore& p = sim.particles();
  const analysis::ParticleArrays arrays{p.position, p.radius, p.material, p.mass};
  nlohmann::json out;
  switch (e.type) {
    case casefile::AnalysisType::angle_of_repose:
      out = analysis::angle_of_repose(
          arrays, analysis::angle_of_repose_options(e.options, material_names_));
      break;
    case casefile::AnalysisType::sampler_smh:
      out = analysis::sampler_smh(arrays, analysis::sampler_options(e.options, material_names_));
      break;
    case casefile::AnalysisType::mixing_index:
      out = analysis::mixing_index(arrays,
                                   analysis::mixing_index_options(e.options, material_names_));
      break;
    case casefile::AnalysisType::kinetic_energy: {
      const analysis::MotionArrays motion{p.velocity, p.omega, p.mass, p.radius};
      out = analysis::summary_json(analysis::kinetic_energy(motion),
                                   analysis::kinetic_energy_options(e.options));
      break;
    }
    case casefile::AnalysisType::body_load:
      out = body_load(e, sim);
      break;
  }
  return out;
}

// The last step's load on the named wall or body; null before the first step.
nlohmann::json AnalysisRunner::body_load(const Entry& e, const core::Simulation& sim) const {
  const std::string body = analysis::body_load_options(e.options).body;
  for (std::size_t w = 0; w < sim.walls().size(); ++w) {
    if (sim.walls()[w]->name() != body) continue;
    const auto l = sim.last_load(w);
    if (!l) return nullptr;
    return analysis::BodyLoadSample{sim.time(), l->force, l->torque, l->power};
  }
  throw std::logic_error("body_load: no wall named " + body);  // the case checked the name
}

nlohmann::json AnalysisRunner::body_load_means(const Entry& e) const {
  const auto o = analysis::body_load_options(e.options);
  std::vector<analysis::BodyLoadSample> samples;
  const auto& s = series_.at(e.name);
  for (std::size_t k = 0; k < s["time"].size(); ++k)
    if (!s["value"][k].is_null())
      samples.push_back(analysis::sample_from_json(s["time"][k].get<double>(), s["value"][k]));
  nlohmann::json means = analysis::body_load_means(samples, o.from, o.to);
  means["from"] = o.from;
  means["to"] = std::isfinite(o.to) ? nlohmann::json(o.to) : nlohmann::json(nullptr);
  return means;
}

void AnalysisRunner::on_frame(double time, const core::Simulation& sim) {
  for (const auto& e : entries_) {
    if (!e.every_frame) continue;
    auto& s = series_[e.name];
    s["time"].push_back(time);
    s["value"].push_back(evaluate(e, sim));
  }
}

nlohmann::json AnalysisRunner::finish(double time, const core::Simulation& sim, bool new_frame) {
  if (new_frame) on_frame(time, sim);  // the final state closes every series
  nlohmann::json out = nlohmann::json::object();
  for (const auto& e : entries_) {
    if (e.every_frame) {
      out[e.name] = series_[e.name]["value"].back();
      out[e.name]["series"] = series_[e.name];
    } else {
      out[e.name] = evaluate(e, sim);
    }
    if (e.type == casefile::AnalysisType::body_load) out[e.name]["mean"] = body_load_means(e);
  }
  return out;
}

}  // namespace wetmix::app
