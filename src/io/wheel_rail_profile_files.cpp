// Reading wheel/rail profiles (SIMPACK .prw/.prr, CSV) and writing the DYTSI-format contact
// table (formats in wheel_rail_profile_files.hpp).
#include "io/wheel_rail_profile_files.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "io/profile_reader.hpp"
#include "io/text_file.hpp"

namespace vdsim::io {
namespace {

// A whole token as a number; a leading '+' (as SIMPACK writes them) is accepted.
bool parse_double(const std::string& text, double& v) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e;
}

std::string lower_ext(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

contact::ProfilePoints read_simpack(const std::string& path, ProfileRole role) {
  std::ifstream in(path);
  if (!in) throw InputError({{path, 0, 0, "", "cannot open the profile file"}});
  std::vector<Diagnostic> problems;
  auto problem = [&](int line, const std::string& m) {
    if (problems.size() < 20) problems.push_back({path, line, 0, "", m});
  };
  enum class Block { none, header, spline, points } block = Block::none;
  std::map<std::string, std::pair<std::string, int>> opt;  // key → (value, line)
  contact::ProfilePoints p;
  p.origin = path;
  std::string raw;
  int lineno = 0, type_line = 0;
  bool saw_points = false, saw_end = false;
  while (std::getline(in, raw)) {
    ++lineno;
    const auto bang = raw.find('!');
    const std::string line = trim_blanks(bang == std::string::npos ? raw : raw.substr(0, bang));
    if (line.empty()) continue;
    if (line == "header.begin") {
      block = Block::header;
      continue;
    }
    if (line == "header.end" || line == "spline.end") {
      block = Block::none;
      continue;
    }
    if (line == "spline.begin") {
      block = Block::spline;
      continue;
    }
    if (line == "point.begin") {
      block = Block::points;
      saw_points = true;
      continue;
    }
    if (line == "point.end") {
      block = Block::spline;
      saw_end = true;
      continue;
    }
    if (block == Block::points) {
      std::istringstream ss(line);
      std::vector<std::string> tok;
      for (std::string t; ss >> t;) tok.push_back(t);
      double y = 0, z = 0, w = 1;
      if (tok.size() < 2 || tok.size() > 3 || !parse_double(tok[0], y) ||
          !parse_double(tok[1], z) || (tok.size() == 3 && !parse_double(tok[2], w))) {
        problem(lineno, "expected a profile point \"y z [weight]\" (numbers), got '" + line + "'");
        continue;
      }
      if (!std::isfinite(y) || !std::isfinite(z)) {
        problem(lineno, "the profile point is not finite (NaN or infinite): '" + line + "'");
        continue;
      }
      if (w != 1.0) problem(lineno, "point weights other than 1 are not supported");
      p.s.push_back(y);
      p.z.push_back(z);
      p.line.push_back(lineno);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      problem(lineno, "expected 'key = value', a block keyword or a point, got '" + line + "'");
      continue;
    }
    std::string key = trim_blanks(line.substr(0, eq)), value = trim_blanks(line.substr(eq + 1));
    if (block == Block::header && key == "type") type_line = lineno;
    opt[(block == Block::header ? "header." : "") + key] = {value, lineno};
  }
  if (!saw_points || !saw_end)
    problem(lineno, "no point.begin … point.end block of profile points");
  auto number = [&](const std::string& key, double fallback) {
    const auto it = opt.find(key);
    if (it == opt.end()) return fallback;
    double v = 0;
    if (!parse_double(it->second.first, v)) {
      problem(it->second.second, key + ": '" + it->second.first + "' is not a number");
      return fallback;
    }
    return v;
  };
  const double type = number("header.type", -1);
  const double want = role == ProfileRole::wheel ? 1 : 0;
  if (type != want)
    problem(type_line, std::string("this is a ") +
                           (type == 1   ? "wheel"
                            : type == 0 ? "rail"
                                        : "profile of unknown type") +
                           " profile (header type " + std::to_string(static_cast<int>(type)) +
                           "), but it is used as the " +
                           (role == ProfileRole::wheel ? "wheel (type 1)" : "rail (type 0)"));
  const double f = number("units.len.f", 1.0);
  if (!(f > 0)) problem(opt["units.len.f"].second, "units.len.f must be > 0");
  for (const char* k : {"rotate", "point.dist.min", "approx.smooth"})
    if (number(k, 0.0) != 0.0)
      problem(opt[k].second, std::string(k) +
                                 " is not applied by vdsim: give the rail inclination with "
                                 "`inclination` and smoothing with `smoothing` instead, and "
                                 "set it to 0 here");
  if (!problems.empty()) throw InputError(std::move(problems));
  const double sy = number("shift.y", 0.0), sz = number("shift.z", 0.0);
  const double ylo = number("bound.y.min", 1), yhi = number("bound.y.max", 0);
  const double zlo = number("bound.z.min", 1), zhi = number("bound.z.max", 0);
  const bool my = number("mirror.y", 0) != 0, mz = number("mirror.z", 0) != 0;
  contact::ProfilePoints q;
  q.origin = path;
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    double y = p.s[i] + sy, z = p.z[i] + sz;
    if (ylo < yhi && (y < ylo || y > yhi)) continue;
    if (zlo < zhi && (z < zlo || z > zhi)) continue;
    if (my) y = -y;
    if (mz) z = -z;
    q.s.push_back(y / f);
    q.z.push_back(z / f);
    q.line.push_back(p.line[i]);
  }
  return q;
}

contact::ProfilePoints read_csv(const std::string& path) {
  const ProfileTable t = read_profile_csv(path, "m", "m");
  if (t.columns.size() != 2)
    throw InputError({{path, t.lines.empty() ? 1 : t.lines.front() - 1, 0, "",
                       "a wheel or rail profile has two columns, lateral and vertical (e.g. "
                       "\"lateral [mm], vertical [mm]\"), got " +
                           std::to_string(t.columns.size())}});
  contact::ProfilePoints p;
  p.origin = path;
  p.s = t.columns[0];
  p.z = t.columns[1];
  p.line = t.lines;
  return p;
}

}  // namespace

contact::ProfilePoints read_wheel_rail_profile(const std::string& path, ProfileRole role,
                                               const ProfileFileOptions& o) {
  const std::string ext = lower_ext(path);
  contact::ProfilePoints p;
  if (ext == "prw" || ext == "prr")
    p = read_simpack(path, role);
  else if (ext == "csv")
    p = read_csv(path);
  else
    throw InputError({{path, 0, 0, "",
                       "unknown profile format '." + ext +
                           "': expected a SIMPACK profile (.prw wheel, .prr rail) or a CSV "
                           "(.csv) with lateral and vertical columns"}});
  if (o.mirror_lateral)
    for (double& s : p.s) s = -s;
  if (o.vertical_up)
    for (double& z : p.z) z = -z;
  // Take the points in the order that makes s increase (SIMPACK's `inversion` flag and CSVs
  // listed from the field side are both fine); a profile that turns back is caught by the curve.
  if (p.s.size() >= 2 && p.s.front() > p.s.back()) {
    std::reverse(p.s.begin(), p.s.end());
    std::reverse(p.z.begin(), p.z.end());
    std::reverse(p.line.begin(), p.line.end());
  }
  return p;
}

void write_dytsi_contact_table(const std::string& path,
                               const std::vector<contact::ShiftResult>& sweep,
                               const std::string& comment) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError({{path, 0, 0, "", "cannot write the contact table"}});
  std::fprintf(f, "# %s\n", comment.c_str());
  std::fprintf(f,
               "\"rh(51)\" \"Normalforce\" \"DATAN(TANDJA(1,1))\" \"a(1,1)\" \"b(1,1)\" "
               "\"BJA(2,1,1)+0,75\" \"R0J(1,1)\" \"c11\" \"c22\" \"c23\" \"BJA(3,1,1)\" "
               "\"Penetration\" \"BJA(2,1,1)+0.75+rh(51)\"\n");
  for (const auto& s : sweep) {
    if (!s.continuous) continue;  // a fold: the table interpolates across the jump
    const auto& e = s.left.equivalent;
    std::fprintf(f,
                 "%.10e %.10e %.10e %.10e %.10e %.10e %.10e %.10e %.10e %.10e %.10e %.10e "
                 "%.10e\n",
                 s.y, std::max(e.normal_force, 0.0), e.angle, e.a, e.b, e.contact_position,
                 e.rolling_radius, e.c11, e.c22, e.c23, e.height, e.penetration, 0.0);
  }
  if (std::fclose(f) != 0) throw InputError({{path, 0, 0, "", "error writing the contact table"}});
}

}  // namespace vdsim::io
