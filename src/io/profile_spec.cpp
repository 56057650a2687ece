#include "io/profile_spec.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "core/format.hpp"
#include "core/layout.hpp"
#include "excitation/excitation.hpp"
#include "excitation/features.hpp"
#include "excitation/generate.hpp"
#include "excitation/spectra.hpp"
#include "io/profile_files.hpp"
#include "io/profile_reader.hpp"
#include "io/spectrum_spec.hpp"
#include "io/text_file.hpp"

namespace vdsim::io {

namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;

bool is_rail_channel(const std::string& c) {
  return c == "alignment" || c == "vertical" || c == "cross_level" || c == "gauge";
}

// Default seed offset: the channel's index among alignment, vertical, cross_level, gauge, left,
// right, so channels left to their defaults get independent phases; a coherent pair uses left's.
long channel_index(const std::string& channel, bool coherent_pair) {
  const auto& known = known_excitation_channels();
  const std::string c = coherent_pair ? "left" : channel;
  const auto it = std::find(known.begin(), known.end(), c);
  return it == known.end() ? 0 : static_cast<long>(it - known.begin());
}

fs::path resolve(const std::string& p, const fs::path& base_dir) {
  fs::path q(p);
  return q.is_relative() ? base_dir / q : q;
}

}  // namespace

std::shared_ptr<const Spectrum> spectrum_for_channel(std::shared_ptr<const Spectrum> s,
                                                     const std::string& channel) {
  if (s->unit() != "rad^2/(rad/m)") return s;
  // German cross-level is an angle spectrum; the cross_level channel is a height difference
  // between the rails: Δh = 2b φ, so S_Δh = (2b)² S_φ (irregularities.md).
  if (channel != "cross_level")
    throw Error(s->describe() +
                " is a spectrum of an angle (rad^2/(rad/m)); it fits the "
                "cross_level channel only");
  const double b = GermanSpectrum::contact_half_distance;
  return std::make_shared<ScaledSpectrum>(
      s, 4 * b * b, "m^2/(rad/m)",
      "angle as a height difference over 2b = " + format_number(2 * b) + " m");
}

std::shared_ptr<const Spectrum> channel_spectrum(const std::string& text, const std::string& option,
                                                 const std::string& channel) {
  return spectrum_for_channel(
      parse_spectrum(text, option, is_rail_channel(channel) ? channel : "vertical"), channel);
}

namespace {

// spectrum: "fra:4" | {type: fra, class: 4, channel: alignment} | ...
std::shared_ptr<const Spectrum> read_spectrum(ConfigNode& n, const std::string& channel,
                                              const fs::path& base_dir) {
  const std::string default_channel = is_rail_channel(channel) ? channel : "vertical";
  const YAML::Node v = n.raw("spectrum");
  std::shared_ptr<const Spectrum> out;
  if (!v || v.IsNull()) {
    n.error_at("spectrum",
               "missing required key (expected a spectrum such as fra:4, "
               "german-low, iso8608:C, table:psd.csv, or a mapping {type: ...})");
    return nullptr;
  }
  if (v.IsScalar()) {
    std::string text = v.Scalar();
    if (text.rfind("table:", 0) == 0) text = "table:" + resolve(text.substr(6), base_dir).string();
    try {
      out = parse_spectrum(text, n.key_path("spectrum"), default_channel);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics())
        n.error_at("spectrum", d.file == "command line" ? d.message : "in " + d.str());
    } catch (const Error& e) {
      n.error_at("spectrum", e.what());
    }
  } else if (v.IsMap()) {
    ConfigNode s(v, n.key_path("spectrum"), n.context());
    const auto type = s.string("type", true, {"german", "fra", "iso8608", "table"});
    try {
      if (type && *type == "german") {
        const auto level = s.string("level", true, {"low", "high"});
        const std::string ch = s.string("channel", false).value_or(default_channel);
        if (level)
          out = std::make_shared<GermanSpectrum>(*level == "high", track_channel_from_string(ch));
      } else if (type && *type == "fra") {
        const auto cls = s.integer("class", true, 1, 6);
        const std::string ch = s.string("channel", false).value_or(default_channel);
        if (cls)
          out =
              std::make_shared<FraSpectrum>(static_cast<int>(*cls), track_channel_from_string(ch));
      } else if (type && *type == "iso8608") {
        const auto cls = s.string("class", false, {"A", "B", "C", "D", "E", "F", "G", "H"});
        const auto gd = s.quantity("gd_n0", "m^3", false);
        const double w = s.number("waviness", false).value_or(2.0);
        const double n0 = s.quantity_or("n0", "1/m", 0.1);
        if (cls.has_value() == gd.has_value())
          s.error_at("class",
                     "give either class (A … H, the class's geometric mean G_d(n0)) or "
                     "gd_n0 (m^3), not both or neither");
        else if (cls)
          out = std::make_shared<Iso8608Spectrum>(16e-6 * std::pow(4.0, (*cls)[0] - 'A'), w, n0);
        else
          out = std::make_shared<Iso8608Spectrum>(*gd, w, n0);
      } else if (type && *type == "table") {
        if (const auto path = s.string("path", true)) {
          const std::string p = resolve(*path, base_dir).string();
          try {
            const ProfileTable t = read_profile_csv(p, "m^2/(rad/m)", "rad/m");
            out = std::make_shared<TabulatedSpectrum>(t.columns[0], t.columns[1], p);
          } catch (const InputError& e) {
            for (const auto& d : e.diagnostics()) s.error_at("path", "in " + d.str());
          }
        }
      }
    } catch (const Error& e) {
      s.error_at("type", e.what());
      out = nullptr;
    }
    s.finish();
  } else {
    n.error_at("spectrum", "expected a spectrum string or a mapping, got " + show(v));
  }
  if (!out) return nullptr;
  try {
    return spectrum_for_channel(out, channel);
  } catch (const Error& e) {
    n.error_at("spectrum", e.what());
  }
  return nullptr;
}

// band: [w1, w2] — two wavelengths, either order.
std::optional<std::pair<double, double>> read_band(ConfigNode& n, bool required) {
  const auto band = n.quantity_list("band", "m", required);
  if (!band) return std::nullopt;
  if (band->size() != 2 || !((*band)[0] > 0) || !((*band)[1] > 0) || (*band)[0] == (*band)[1]) {
    n.error_at("band", "expected two different positive wavelengths, e.g. [\"1.5 m\", \"300 m\"]");
    return std::nullopt;
  }
  return std::pair{std::min((*band)[0], (*band)[1]), std::max((*band)[0], (*band)[1])};
}

// What a generated profile may take: half the physical memory, at most 4 GB (a track's input
// is a small part of a run; more is almost always a mistaken length or dx), at least 1 GB.
double generation_memory_limit() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  const double phys =
      pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 8e9;
  return std::max(1e9, std::min(4e9, 0.5 * phys));
}

std::shared_ptr<const Profile> read_random(ConfigNode& n, const std::string& channel,
                                           const fs::path& base_dir, const ProfileDefaults& d) {
  const std::size_t before = n.context().diagnostics().size();
  auto clean = [&] { return n.context().diagnostics().size() == before; };
  RandomProfileSpec spec;
  spec.spectrum = read_spectrum(n, channel, base_dir);
  const auto band = read_band(n, true);
  const auto method = n.string("method", false, {"ifft", "cosines"});
  const std::string m = method ? *method : d.method.value_or("ifft");
  spec.method = m == "cosines" ? GenerationMethod::cosines : GenerationMethod::ifft;
  const auto components = n.integer("components", false, 1, 1000000);
  if (components && spec.method == GenerationMethod::ifft)
    n.error_at("components",
               "is for method: cosines (the inverse FFT has one cell per grid "
               "frequency)");
  if (components) spec.components = static_cast<int>(*components);
  const auto dx = n.quantity("dx", "m", false);
  const auto length = n.quantity("length", "m", false);
  spec.start = n.quantity_or("from", "m", d.from);
  Coherence coh;
  bool coherent = false;
  if (auto c = n.child("coherence", false)) {
    coherent = true;
    if (channel != "left" && channel != "right")
      n.error_at("coherence",
                 "a coherence generates the road's left and right tracks together: "
                 "it belongs on the channels left and right, not " +
                     channel);
    coh.track_width = c->quantity("track_width", "m", true).value_or(0.0);
    coh.omega_p = c->number("omega_p", true).value_or(0.0);
    coh.a = c->number("a", false).value_or(1.0);
    coh.w = c->number("w", false).value_or(2.0);
    coh.p = c->number("p", false).value_or(1.0);
    try {
      if (c->context().diagnostics().size() == before) coh.validate();
    } catch (const Error& e) {
      n.error_at("coherence", e.what());
    }
    c->finish();
  }
  const auto seed = n.integer("seed", false, 0, 9007199254740992L);
  spec.seed = static_cast<unsigned long long>(
      seed ? *seed : d.seed_base + channel_index(channel, coherent));
  if (band) {
    spec.Omega_min = 2 * pi / band->second;
    spec.Omega_max = 2 * pi / band->first;
  }
  // Grid: dx defaults to λ_min/8 for the inverse FFT (and for cosines when the caller gives a
  // grid); cosines without any dx are evaluated exactly.
  if (dx)
    spec.dx = *dx;
  else if (d.dx)
    spec.dx = *d.dx;
  else if (spec.method == GenerationMethod::ifft && band)
    spec.dx = band->first / 8;
  spec.length = length ? *length : d.length.value_or(0.0);
  const bool grid = spec.dx > 0;
  if (dx && !(*dx > 0)) n.error_at("dx", "must be > 0 m, got " + format_number(*dx));
  if (grid && !(spec.length > 0))
    n.error_at(length ? "length" : "type",
               length ? "must be > 0 m, got " + format_number(spec.length)
                      : "a generated profile on a grid needs its length (e.g. length: \"5 km\"); "
                        "it covers from … from + length");
  if (grid && band && spec.Omega_max * spec.dx > pi)
    n.error_at(dx ? "dx" : "band",
               "dx = " + format_number(spec.dx) + " m is too coarse for the shortest wavelength " +
                   format_number(band->first) + " m: need dx <= " + format_number(band->first / 2) +
                   " m (two samples per wavelength), better " + format_number(band->first / 8) +
                   " m");
  if (grid && spec.length / spec.dx > 2e8) {
    n.error_at("length", "gives more than 2e8 samples at dx = " + format_number(spec.dx) +
                             " m; use a coarser dx or a shorter length");
  } else if (grid && spec.length > 0 && spec.dx > 0) {
    // The inverse FFT holds the values and a padded complex spectrum: ~40 bytes per sample.
    const double samples = spec.length / spec.dx + 1;
    const double need = samples * 40.0 * (coherent ? 2.0 : 1.0);
    const double limit = generation_memory_limit();
    if (need > limit)
      n.error_at("length",
                 "gives " + format_number(samples) + " samples at dx = " + format_number(spec.dx) +
                     " m, which need about " + format_number(need / 1e9) +
                     " GB of memory to generate (40 bytes " + "per sample); the limit is " +
                     format_number(limit / 1e9) +
                     " GB (half this machine's memory, at most 4 GB); use a coarser dx or a "
                     "shorter "
                     "length");
  }
  // Generation is the expensive part: only once every cheap check of the whole config passed
  // (run_config reads the track last), so a bad key elsewhere is reported at once.
  if (!clean() || !spec.spectrum || !band || !n.context().ok()) return nullptr;
  try {
    if (coherent) {
      const ProfilePair pair = generate_road_pair(spec, coh);
      return channel == "left" ? pair.left : pair.right;
    }
    return generate_profile(spec);
  } catch (const Error& e) {
    n.error_at("type", e.what());
  }
  return nullptr;
}

// file / hdf5: a measured table, conditioned (io/profile_files.hpp).
std::shared_ptr<const Profile> read_measured(ConfigNode& n, const std::string& type,
                                             const std::string& channel, const fs::path& base_dir) {
  const auto path = n.string("path", true);
  MeasuredOptions o;
  o.column = n.string("column", false).value_or(channel);
  std::string dataset = "profile";
  if (type == "hdf5") {
    dataset = n.string("dataset", false).value_or("profile");
    o.dataset = dataset.empty() || dataset[0] != '/' ? "/" + dataset : dataset;
  }
  o.resample = n.quantity_or("resample", "m", 0.0);
  if (o.resample < 0) n.error_at("resample", "must be > 0 m (or absent: keep the samples)");
  if (const auto band = read_band(n, false)) {
    o.lambda_min = band->first;
    o.lambda_max = band->second;
  }
  o.taper = n.number("band_taper", false).value_or(0.0);
  if (!(o.taper >= 0 && o.taper < 1)) n.error_at("band_taper", "must be in [0, 1) (0: ideal mask)");
  o.max_gap = n.quantity_or("max_gap", "m", 0.0);
  if (o.max_gap < 0) n.error_at("max_gap", "must be > 0 m (or absent: 10 × the median spacing)");
  // units: {distance: ft, alignment: in} for a CSV whose header has no units (issue 16).
  std::map<std::string, std::string> units;
  if (auto u = n.child("units", false)) {
    for (const auto& kv : u->node()) {
      const std::string column = kv.first.Scalar();
      if (const auto unit = u->string(column, true)) units[column] = *unit;
    }
    u->finish();
  }
  if (!path) return nullptr;
  const std::string p = resolve(*path, base_dir).string();
  try {
    const ProfileTable t =
        type == "hdf5" ? read_profile_hdf5(p, o.dataset) : read_profile_csv(p, "m", "m", units);
    return measured_profile(t, o);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) n.error_at("path", "in profile " + d.str());
  } catch (const Error& e) {
    n.error_at("path", e.what());
  }
  return nullptr;
}

}  // namespace

std::shared_ptr<const Profile> read_profile_node(ConfigNode n, const std::string& channel,
                                                 const fs::path& base_dir,
                                                 const ProfileDefaults& defaults) {
  const auto type = n.string(
      "type", true,
      {"sinusoid", "step", "kink", "cosine_bump", "pothole", "file", "hdf5", "random", "sum"});
  if (!type) {
    n.finish();
    return nullptr;
  }
  std::shared_ptr<const Profile> out;
  const std::size_t before = n.context().diagnostics().size();
  auto clean = [&] { return n.context().diagnostics().size() == before; };
  auto positive = [&](const char* key, double v) {
    if (!(v > 0.0)) n.error_at(key, "must be > 0 m, got " + format_number(v));
  };
  try {
    if (*type == "sinusoid") {
      const auto a = n.quantity("amplitude", "m", true);
      const auto w = n.quantity("wavelength", "m", true);
      const double ph = n.quantity_or("phase", "rad", 0.0);
      if (w) positive("wavelength", *w);
      if (a && w && clean()) out = std::make_shared<Sinusoid>(*a, *w, ph);
    } else if (*type == "step") {
      const auto a = n.quantity("amplitude", "m", true);
      const auto at = n.quantity("at", "m", true);
      const double len = n.quantity_or("length", "m", 1.0);
      positive("length", len);
      if (a && at && clean()) out = std::make_shared<SmoothStep>(*a, *at, len);
    } else if (*type == "kink") {
      const auto ang = n.quantity("angle", "rad", true);
      const auto at = n.quantity("at", "m", true);
      const double len = n.quantity_or("length", "m", 1.0);
      positive("length", len);
      if (ang && at && clean()) out = std::make_shared<Kink>(*ang, *at, len);
    } else if (*type == "cosine_bump") {
      const auto h = n.quantity("height", "m", true);
      const auto at = n.quantity("at", "m", true);
      const auto len = n.quantity("length", "m", true);
      if (len) positive("length", *len);
      if (h && at && len && clean()) out = std::make_shared<CosineBump>(*h, *at, *len);
    } else if (*type == "pothole") {
      const auto depth = n.quantity("depth", "m", true);
      const auto at = n.quantity("at", "m", true);
      const auto len = n.quantity("length", "m", true);
      if (len) positive("length", *len);
      const double edge = n.quantity_or("edge", "m", len ? *len / 4 : 0.0);
      if (len && *len > 0 && !(edge > 0 && edge <= *len / 2))
        n.error_at("edge", "must be in (0, length/2] = (0, " + format_number(*len / 2) +
                               "] m, got " + format_number(edge));
      if (depth && at && len && clean()) out = std::make_shared<Pothole>(*depth, *at, *len, edge);
    } else if (*type == "file" || *type == "hdf5") {
      out = read_measured(n, *type, channel, base_dir);
    } else if (*type == "random") {
      out = read_random(n, channel, base_dir, defaults);
    } else if (*type == "sum") {
      const YAML::Node parts = n.raw("parts");
      if (!parts || !parts.IsSequence() || parts.size() == 0) {
        n.error_at("parts", "expected a list of profiles to add, got " + show(parts));
      } else {
        std::vector<std::shared_ptr<const Profile>> list;
        for (std::size_t i = 0; i < parts.size(); ++i) {
          auto p = read_profile_node(
              ConfigNode(parts[i], n.key_path("parts") + "[" + std::to_string(i) + "]",
                         n.context()),
              channel, base_dir, defaults);
          if (p) list.push_back(p);
        }
        if (list.size() == parts.size()) out = std::make_shared<SumProfile>(list);
      }
    }
  } catch (const Error& e) {
    n.error_at("type", e.what());
    out = nullptr;
  }
  // Any profile may be faded in from zero: fade_in: {from: "30 m", length: "50 m"}.
  if (auto f = n.child("fade_in", false)) {
    const double from = f->quantity_or("from", "m", 0.0);
    const auto len = f->quantity("length", "m", true);
    if (len && !(*len > 0.0)) f->error_at("length", "must be > 0 m, got " + format_number(*len));
    f->finish();
    if (out && len && clean()) out = std::make_shared<FadeIn>(out, from, *len);
  }
  n.finish();
  return clean() ? out : nullptr;
}

GenerateSpec load_generate_spec(const std::string& path,
                                const std::vector<std::string>& overrides) {
  GenerateSpec g;
  g.file = path;
  g.text = read_text_file(path, "profile spec");
  ConfigContext ctx(path);
  YAML::Node root = load_yaml(g.text, path);
  apply_overrides(root, overrides, ctx);
  const fs::path base_dir =
      fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  ConfigNode top(root, "", ctx);
  top.string("description", false);
  g.from = top.quantity_or("from", "m", 0.0);
  const auto length = top.quantity("length", "m", true);
  const auto dx = top.quantity("dx", "m", true);
  if (length && !(*length > 0))
    top.error_at("length", "must be > 0 m, got " + format_number(*length));
  if (dx && !(*dx > 0)) top.error_at("dx", "must be > 0 m, got " + format_number(*dx));
  if (length && dx && *dx > 0 && *length / *dx > 2e8)
    top.error_at("dx", "gives more than 2e8 samples; use a coarser dx or a shorter length");
  ProfileDefaults d;
  d.from = g.from;
  d.length = length;
  d.dx = dx;
  d.seed_base = top.integer("seed", false, 0, 9007199254740992L).value_or(1);
  d.method = top.string("method", false, {"ifft", "cosines"});
  if (length) g.length = *length;
  if (dx) g.dx = *dx;
  std::map<std::string, std::shared_ptr<const Profile>> found;
  const bool grid_ok = ctx.ok();
  if (auto ch = top.child("channels", true)) {
    const auto& known = known_excitation_channels();
    if (ch->node().size() == 0)
      top.error_at("channels",
                   "no channels; give at least one, e.g. alignment: {type: random, ...}");
    for (const auto& kv : ch->node()) {
      const std::string name = kv.first.Scalar();
      ch->has(name);
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string msg = "unknown channel '" + name + "'";
        const std::string near = closest_match(name, known);
        if (!near.empty()) msg += " (did you mean '" + near + "'?)";
        msg += "; channels are:";
        for (const auto& k : known) msg += " " + k;
        ctx.error(kv.first.Mark(), ch->key_path(name), msg);
        continue;
      }
      if (!kv.second.IsMap()) {
        ch->error_at(name, "expected a profile mapping {type: ...}, got " + show(kv.second));
        continue;
      }
      auto p = read_profile_node(ConfigNode(kv.second, ch->key_path(name), ctx), name, base_dir, d);
      if (!p || !grid_ok) continue;
      // Every output sample must lie in the profile's domain.
      const double end = g.from + g.dx * std::floor(g.length / g.dx + 1e-9);
      if (p->begin() > g.from + 1e-9 * g.length || p->end() < end - 1e-9 * g.length)
        ch->error_at(name, "the profile covers " + format_number(p->begin()) + " … " +
                               format_number(p->end()) + " m but the output needs " +
                               format_number(g.from) + " … " + format_number(end) + " m");
      else
        found[name] = p;
    }
    ch->finish();
  }
  top.finish();
  ctx.throw_if_any();
  for (const auto& c : known_excitation_channels())
    if (found.count(c)) {
      g.channels.push_back(c);
      g.profiles.push_back(found[c]);
    }
  return g;
}

}  // namespace vdsim::io
