#include "analysis/body_load.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/input_error.hpp"
#include "analysis/option_reader.hpp"

namespace wetmix::analysis {

BodyLoadOptions body_load_options(const nlohmann::json& options) {
  detail::OptionReader in(options, "body_load", {});
  BodyLoadOptions o;
  if (!in.has("body")) in.fail("body", "required: the name of a [[bodies]] or [[walls]] entry");
  const nlohmann::json& body = in.raw("body");
  if (!body.is_string()) in.fail("body", "expected the name of a [[bodies]] or [[walls]] entry");
  o.body = body.get<std::string>();
  o.from = in.number("from", o.from);
  o.to = in.number("to", o.to);
  if (!(o.from >= 0.0) || !std::isfinite(o.from)) in.fail("from", "must be a time ≥ 0 in s");
  if (!(o.to > o.from)) in.fail("to", "must be later than from");
  in.reject_unknown();
  return o;
}

BodyLoadMeans body_load_means(std::span<const BodyLoadSample> samples, double from, double to) {
  BodyLoadMeans m;
  for (const auto& s : samples) {
    if (s.time < from || s.time > to) continue;
    ++m.samples;
    m.force += s.force;
    m.torque += s.torque;
    m.power += s.power;
  }
  if (m.samples == 0) return m;
  m.force /= m.samples;
  m.torque /= m.samples;
  m.power /= m.samples;
  if (m.samples < 2) return m;
  double squares = 0.0;
  for (const auto& s : samples)
    if (s.time >= from && s.time <= to) squares += (s.power - m.power) * (s.power - m.power);
  m.power_sd = std::sqrt(squares / (m.samples - 1));
  return m;
}

namespace {
nlohmann::json vector_json(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}
Eigen::Vector3d vector_of(const nlohmann::json& a) {
  return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()};
}
}  // namespace

void to_json(nlohmann::json& out, const BodyLoadSample& s) {
  out = {{"force", vector_json(s.force)}, {"torque", vector_json(s.torque)}, {"power", s.power}};
}

BodyLoadSample sample_from_json(double time, const nlohmann::json& value) {
  BodyLoadSample s;
  s.time = time;
  s.force = vector_of(value.at("force"));
  s.torque = vector_of(value.at("torque"));
  s.power = value.at("power").get<double>();
  return s;
}

void to_json(nlohmann::json& out, const BodyLoadMeans& m) {
  out = {{"samples", m.samples}};
  if (m.samples == 0) {
    out["force"] = out["torque"] = out["power"] = out["power_sd"] = nullptr;
    return;
  }
  out["force"] = vector_json(m.force);
  out["torque"] = vector_json(m.torque);
  out["power"] = m.power;
  out["power_sd"] = m.power_sd ? nlohmann::json(*m.power_sd) : nlohmann::json(nullptr);
}

}  // namespace wetmix::analysis
