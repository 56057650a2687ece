// `geometry: {type: profiles, …}` of a rail vehicle's wheel_rail section, and the spec file of
// `vdsim contact` (the same keys at its top level): a wheel and a rail profile, their placement
// and the contact search, turned into the contact table the models use — computed once, at
// load.
//
//   wheel: ../profiles/S1002.prw         # or {file: w.csv, mirror_lateral: false, vertical: down}
//   rail: ../profiles/UIC60.prr          # (same forms)
//   inclination: 1/40                    # 1/20, 1:40, none (built into the file), "0.025 rad"
//   gauge: "1435 mm"                     # between the gauge points …
//   gauge_depth: "14 mm"                 # … this far below the rail top (default 14 mm)
//   flange_back: "1360 mm"               # back-to-back distance of the wheels
//   flange_back_at: "-70 mm"             # wheel-profile s of the back face (default: innermost
//                                        #   point of the profile)
//   rolling_radius: "460 mm"             # radius at the wheel profile's z = 0 (default: the
//                                        #   vehicle's r0)
//   axle_load: "100 kN"                  # default: wheel_rail.axle_load
//   smoothing: "0 mm"                    # smoothing length L of the profile splines
//   young_modulus: "210 GPa"             # poisson_ratio: 0.28
//   shifts: {max: "10 mm", step: "0.01 mm"}   # the table's lateral shifts, −max … max
//   scan_step: "0.1 mm"                  # wheel sampling of the contact search
//
// Errors are collected on the ConfigNode (file:line of the key); a profile file's own errors
// name that file and its line.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/table.hpp"
#include "io/config_node.hpp"
#include "models/contact/wheel_rail_pair.hpp"
#include "models/elements/contact.hpp"

namespace vdsim::io {

struct ProfileGeometrySpec {
  contact::ProfilePoints wheel, rail;
  contact::PairSettings settings;
  std::vector<double> shifts;  // m, increasing, symmetric about 0
};

struct ProfileGeometryDefaults {
  double rolling_radius = 0.0;  // m (0: the key is required)
  double axle_load = 0.0;       // N (0: the key is required)
};

// Reads the keys above from `g` (not calling finish(), so a caller may read more keys). Returns
// nullopt when an error was recorded.
std::optional<ProfileGeometrySpec> read_profile_geometry_spec(ConfigNode& g,
                                                              const ProfileGeometryDefaults& d);

// The models' geometry from a `type: profiles` block: the spec, the sweep, the table. nullptr
// when an error was recorded on `g`.
std::shared_ptr<const elements::ContactGeometry> make_profile_geometry(
    ConfigNode& g, const ProfileGeometryDefaults& d);

// The spec file of `vdsim contact` (the keys above at its top level, plus `description`), with
// key=value overrides as for --set. `name` is the file named in messages and the base of
// relative profile paths. Throws InputError (every problem, with file and line).
ProfileGeometrySpec parse_contact_spec(const std::string& text, const std::string& name,
                                       const std::vector<std::string>& overrides);
ProfileGeometrySpec load_contact_spec(const std::string& path,
                                      const std::vector<std::string>& overrides);

// What `vdsim contact` computes from a spec (the CLI prints and writes it; vdsim.contact()
// returns it): the sweep, its per-shift table (--csv: columns "y" [m], "delta_r" [m], …, up to
// two contact points per wheel, NaN where a wheel has fewer) and the equivalent conicity against
// the amplitude (--conicity-csv: 0.25 mm steps to the smaller end of the shifts), with the
// centred values.
struct ContactStudy {
  std::vector<contact::ShiftResult> sweep;
  std::size_t centre = 0;              // the row nearest y = 0
  double contact_half_distance = 0.0;  // m, mean of the two wheels' lateral contact positions
  double kg = 0.0;                     // N/m, gravitational stiffness from the normals
  double kg_potential = 0.0;           // N/m, the same from the potential (NaN at a table end)
  double k_psi = 0.0;                  // N m/rad, gravitational yaw stiffness
  double tan_gamma_e_3mm = 0.0;        // EN 15302 harmonic at 3 mm (NaN when out of range)
  ResultTable shifts, conicity;
};
ContactStudy contact_study(const contact::WheelRailPair& pair, const std::vector<double>& shifts);

}  // namespace vdsim::io
