#include "io/wheel_rail_config.hpp"

#include <cmath>
#include <filesystem>

#include "io/contact_table_reader.hpp"
#include "io/profile_geometry_config.hpp"
#include "models/elements/contact.hpp"
#include "models/elements/creep.hpp"

namespace vdsim::io {

rail::WheelRailOptions read_wheel_rail_options(ConfigNode& wr, const WheelRailDefaults& d) {
  rail::WheelRailOptions o;
  const std::filesystem::path file(wr.context().file());
  const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : ".";
  o.friction_coefficient = wr.quantity_or("friction_coefficient", "1", 0.3);
  o.axle_load = wr.quantity_or("axle_load", "N", 0.0);
  if (auto c = wr.child("creep", false)) {
    const std::string law =
        c->string("law", false, {"linear", "johnson_vermeulen", "shen_hedrick_elkins", "polach"})
            .value_or("linear");
    const double a = c->quantity_or("load_oscillation", "1", 0.0);
    try {
      if (law == "johnson_vermeulen")
        o.creep_law = std::make_shared<elements::JohnsonVermeulenCreep>(o.friction_coefficient, a);
      else if (law == "shen_hedrick_elkins")
        o.creep_law = std::make_shared<elements::ShenHedrickElkinsCreep>(o.friction_coefficient);
      else if (law == "polach")
        o.creep_law = std::make_shared<elements::PolachCreep>(o.friction_coefficient);
      else
        o.creep_law = std::make_shared<elements::LinearCreep>();
    } catch (const Error& e) {
      c->error_at("law", e.what());
    }
    if (law != "johnson_vermeulen" && c->has("load_oscillation"))
      c->error_at("load_oscillation", "only the johnson_vermeulen law has a load oscillation");
    c->finish();
  }
  if (auto g = wr.child("geometry", false)) {
    const std::string type =
        g->string("type", true, {"conical", "polynomial", "table", "profiles"}).value_or("conical");
    try {
      if (type == "conical") {
        // The cone of the vehicle's conicity; kg from the cards unless an axle load is meant
        // to give it (gravitational_stiffness: 0 → 2αW/l, Weinstock 3-8).
        const double kg =
            g->quantity_or("gravitational_stiffness", "N/m", d.gravitational_stiffness);
        o.geometry =
            std::make_shared<elements::ConicalGeometry>(d.conicity, d.contact_half_distance, kg);
      } else if (type == "polynomial") {
        // a1 is dimensionless; aN has the unit m^(1−n) and is given as a plain SI number.
        const auto a1 = g->number("a1", true), aN = g->number("aN", false);
        const double n = g->quantity_or("n", "1", 3.0);
        const double d0 = g->quantity_or("delta0", "m", 0.0);
        // Gauge spreading (Weinstock 3-21): 0 = rigid gauge.
        const double ktg = g->quantity_or("gauge_stiffness", "N/m", 0.0);
        if (a1)
          o.geometry = std::make_shared<elements::PolynomialProfileGeometry>(
              *a1, aN.value_or(0.0), n, d0, d.contact_half_distance, d.rolling_radius, ktg);
      } else if (type == "profiles") {  // io/profile_geometry_config.hpp
        o.geometry = make_profile_geometry(*g, {d.rolling_radius, o.axle_load});
      } else {
        const auto file = g->string("file", true);
        g->string("format", false, {"dytsi"});
        if (file) {
          std::filesystem::path f(*file);
          if (f.is_relative()) f = base / f;
          o.geometry = std::make_shared<elements::TabulatedGeometry>(
              read_dytsi_contact_table(f.string(), d.contact_half_distance));
        }
      }
    } catch (const InputError& e) {
      for (const auto& diag : e.diagnostics()) g->error_at("file", diag.str());
    } catch (const Error& e) {
      g->error_at("type", e.what());
    }
    g->finish();
  }
  if (auto f = wr.child("flange", false)) {
    rail::FlangeParameters fp;
    fp.clearance = f->quantity("clearance", "m", true).value_or(NAN);
    fp.stiffness = f->quantity("stiffness", "N/m", true).value_or(NAN);
    fp.flange_angle = f->quantity_or("flange_angle", "rad", fp.flange_angle);
    if (!std::isnan(fp.clearance) && !(fp.clearance > 0)) f->error_at("clearance", "must be > 0 m");
    if (!std::isnan(fp.stiffness) && !(fp.stiffness > 0))
      f->error_at("stiffness", "must be > 0 N/m");
    o.flange = fp;
    f->finish();
  }
  if (auto t = wr.child("track", false)) {
    rail::TrackCompliance tc;
    tc.stiffness = t->quantity("stiffness", "N/m", true).value_or(NAN);
    tc.damping = t->quantity_or("damping", "N*s/m", 0.0);
    tc.mass = t->quantity_or("mass", "kg", 0.0);
    if (!std::isnan(tc.stiffness) && !(tc.stiffness > 0))
      t->error_at("stiffness", "must be > 0 N/m");
    if (tc.mass == 0.0 && !(tc.damping > 0))
      t->error_at("damping", "a massless track needs damping > 0 (or give a mass)");
    o.track = tc;
    t->finish();
  }
  const double default_derail = o.flange ? o.flange->clearance + 0.020 : 0.0;
  o.derailment_displacement = wr.quantity_or("derailment_displacement", "m", default_derail);
  wr.finish();
  return o;
}

}  // namespace vdsim::io
