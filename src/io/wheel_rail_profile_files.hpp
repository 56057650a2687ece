// Wheel and rail cross-section profiles from files, and the contact table written from them.
//
// Profile files (into contact::ProfilePoints, SI, in the frame of models/contact/
// profile_curve.hpp: s positive towards the field side, z positive downwards):
//  - SIMPACK rail-wheel profiles, `.prw` (wheel) and `.prr` (rail): '!' comments (also after a
//    value); `header.begin … header.end` with `type` (1 wheel, 0 rail: checked against the use);
//    `spline.begin … spline.end` with the processing options, of which vdsim applies
//    units.len.f (user length per metre), shift.y/shift.z, bound.y.min/max and
//    bound.z.min/max (when min < max), mirror.y and mirror.z, and refuses a non-zero `rotate`,
//    `point.dist.min` or `approx.smooth` (say so with `inclination` and `smoothing` instead);
//    the points as "y z [weight]" between point.begin and point.end (weights must be 1).
//    The order of the points does not matter (`inversion` only flips it): they are taken in
//    the order that makes s increase.
//  - CSV with a header naming two columns with their units, "lateral [mm], vertical [mm]"
//    (io/profile_reader.hpp), in the same frame; `mirror_lateral` / `vertical: up` in the
//    config adapt other conventions.
// Every error is an InputError naming the file and line.
//
// The contact table: the format `geometry: {type: table, format: dytsi}` reads
// (io/contact_table_reader.hpp, shared/refdata/contact/README.md): per row the LEFT wheel at the
// wheelset's lateral shift y (for the symmetric pair built from one wheel and one rail profile
// the right wheel at y is the left one at −y mirrored, as the reader assumes).
#pragma once

#include <string>
#include <vector>

#include "models/contact/profile_curve.hpp"
#include "models/contact/wheel_rail_pair.hpp"

namespace vdsim::io {

enum class ProfileRole { wheel, rail };

struct ProfileFileOptions {
  bool mirror_lateral = false;  // s → −s after reading
  bool vertical_up = false;     // the file's vertical axis points up (z → −z)
};

contact::ProfilePoints read_wheel_rail_profile(const std::string& path, ProfileRole role,
                                               const ProfileFileOptions& options = {});

// Writes the DYTSI-format table (13 columns, SI) of the left wheel of every shift (rows at a fold
// left out); the header line carries `comment`. The normal force is written as 0 where the
// roll balance would have the wheel lift (the format has no negative loads). Throws InputError when
// the file cannot be written.
void write_dytsi_contact_table(const std::string& path,
                               const std::vector<contact::ShiftResult>& sweep,
                               const std::string& comment);

}  // namespace vdsim::io
