// [[fill]]: particles inserted in a region with a size distribution.
#include <fmt/format.h>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

void read_normal_distribution(TableReader& d, SizeDistribution& out) {
  out.mean = d.number("mean", positive()).value;
  out.sd = d.number("sd", positive()).value;
  // Truncation at mean ± 3 sd unless given (99.7 % of an untruncated normal lies inside).
  const double three_sd_below = out.mean - 3.0 * out.sd;
  if (!(three_sd_below > 0.0) && !d.has("min")) {
    d.fail("min",
           fmt::format("missing (required here: mean - 3 sd = {} m is not > 0)", three_sd_below));
  }
  out.min = d.number("min", positive(), three_sd_below).value;
  out.max = d.number("max", positive(), out.mean + 3.0 * out.sd).value;
  if (!(out.min < out.max)) d.fail("max", fmt::format("must exceed min ({} m)", out.min));
}

// Sieve curve: ascending sizes with the cumulative mass fraction passing each, from 0 to 1.
void read_sieve(TableReader& d, SizeDistribution& out) {
  out.sizes = d.numbers("sizes", positive()).value;
  out.passing = d.numbers("passing", closed(0.0, 1.0)).value;
  if (out.sizes.size() < 2) d.fail("sizes", "needs at least two sieve sizes");
  if (out.passing.size() != out.sizes.size()) {
    d.fail("passing",
           fmt::format("has {} values for {} sizes", out.passing.size(), out.sizes.size()));
  }
  for (std::size_t i = 1; i < out.sizes.size(); ++i) {
    if (!(out.sizes[i] > out.sizes[i - 1])) d.fail("sizes", "must be strictly increasing");
    if (out.passing[i] < out.passing[i - 1]) d.fail("passing", "must not decrease");
  }
  if (out.passing.front() != 0.0 || out.passing.back() != 1.0) {
    d.fail("passing", "must start at 0 and end at 1 (the sizes bound the distribution)");
  }
  out.min = out.sizes.front();
  out.max = out.sizes.back();
}

Sourced<SizeDistribution> read_distribution(TableReader& fill) {
  TableReader d = *fill.sub_table("distribution");
  SizeDistribution out;
  const std::string type = d.text("type", std::nullopt, {"uniform", "normal", "sieve"}).value;
  if (type == "uniform") {
    out.type = DistributionType::uniform;
    out.min = d.number("min", positive()).value;
    out.max = d.number("max", positive()).value;
    if (!(out.min < out.max)) d.fail("max", fmt::format("must exceed min ({} m)", out.min));
  } else if (type == "normal") {
    out.type = DistributionType::normal;
    read_normal_distribution(d, out);
  } else {
    out.type = DistributionType::sieve;
    read_sieve(d, out);
  }
  d.reject_unknown();
  return {out, d.line()};
}

Sourced<SizeDistribution> read_size(TableReader& fill) {
  const bool has_diameter = fill.has("diameter");
  if (has_diameter == fill.has("distribution")) {
    fill.fail("diameter", "give exactly one of diameter and distribution");
  }
  if (!has_diameter) {
    fill.take("diameter");
    return read_distribution(fill);
  }
  fill.take("distribution");
  const Sourced<double> d = fill.number("diameter", positive());
  SizeDistribution out;
  out.diameter = out.min = out.max = d.value;
  return {out, d.line};
}

Sourced<RegionSpec> read_region(TableReader& fill, const CaseSpec& spec) {
  TableReader r = fill.required_table("region");
  RegionSpec out;
  const std::string type = r.text("type", std::nullopt, {"box", "cylinder", "inside"}).value;
  if (type == "box") {
    out.box = read_box(r);
  } else if (type == "cylinder") {
    out.type = RegionType::cylinder;
    out.base = r.vec3("base").value;
    out.axis = r.direction("axis", Vec3::UnitZ()).value;
    out.radius = r.number("radius", positive()).value;
    out.height = r.number("height", positive()).value;
  } else {
    out.type = RegionType::inside;
    out.body = r.text("body").value;
    for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
      if (spec.bodies[i].name.value == out.body) out.body_index = static_cast<int>(i);
    }
    if (out.body_index < 0) {
      r.fail("body",
             fmt::format("unknown body \"{}\" (region inside needs a [[bodies]] mesh)", out.body));
    }
    if (std::optional<TableReader> clip = r.sub_table("clip")) {
      out.clip = read_box(*clip);
      clip->reject_unknown();
    }
  }
  r.reject_unknown();
  return {out, r.line()};
}

void read_amount(TableReader& entry, FillSpec& f) {
  const bool has_count = entry.has("count");
  if (has_count == entry.has("mass")) entry.fail("count", "give exactly one of count and mass");
  f.count = entry.optional_integer("count", 1, INT64_MAX);
  f.mass = entry.optional_number("mass", positive());
}

FillSpec read_fill(TableReader& entry, const CaseSpec& spec) {
  FillSpec f;
  f.line = entry.line();
  f.material = entry.text("material");
  f.material_index = resolve_material(entry, spec, "material", f.material.value);
  f.name = read_name(entry, f.material.value);
  entry.rename(fmt::format("fill[{}]", f.name.value));
  f.size = read_size(entry);
  read_amount(entry, f);
  f.region = read_region(entry, spec);
  f.start = entry.number("start", non_negative(), 0.0);
  if (!(f.start.value < spec.simulation.duration.value)) {
    entry.fail("start", fmt::format("must be earlier than simulation.duration ({} s)",
                                    spec.simulation.duration.value));
  }
  f.rate = entry.optional_number("rate", positive());
  f.velocity = entry.vec3("velocity", Vec3::Zero());
  f.packing = entry.text("packing", "lattice", {"lattice", "random"});
  entry.reject_unknown();
  return f;
}

}  // namespace

void read_fills(TableReader& root, CaseSpec& spec) {
  for (TableReader& entry : root.entries("fill")) spec.fills.push_back(read_fill(entry, spec));
}

}  // namespace wetmix::casefile
