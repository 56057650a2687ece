#include "io/sweep_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "core/layout.hpp"
#include "core/units.hpp"
#include "io/config_node.hpp"
#include "io/text_file.hpp"

namespace vdsim::io {

namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& path, const Diagnostic& where) {
  try {
    return read_text_file(path, "config file");
  } catch (const InputError& e) {
    Diagnostic d = where;
    d.message = "'" + path + "' " + e.diagnostics().front().message;
    throw InputError({d});
  }
}

// A value node as the text an override takes: scalars as they are, anything else as flow YAML.
std::string value_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// ConfigNode::raw gives a null node for an absent key (and so does `key:` with no value).
bool present(const YAML::Node& n) {
  return n.IsDefined() && !n.IsNull();
}

SweepConfig::Where where_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? SweepConfig::Where{m.line + 1, m.column + 1} : SweepConfig::Where{};
}

// "20 m/s" → (20, "m/s"); "3" → (3, ""). nullopt when it does not start with a number.
std::optional<std::pair<double, std::string>> split_quantity(const std::string& text) {
  const char* s = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || !std::isfinite(v)) return std::nullopt;
  std::string unit(end);
  unit.erase(0, unit.find_first_not_of(" \t"));
  unit.erase(unit.find_last_not_of(" \t") + 1);
  return std::make_pair(v, unit);
}

std::string number_text(double v, const std::string& unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return unit.empty() ? std::string(buf) : std::string(buf) + " " + unit;
}

void read_study(ConfigNode& top, SweepStudy& st, ConfigContext& ctx) {
  const YAML::Node n = top.raw("study");
  const std::vector<std::string> types = {"run", "modes", "critical_speed", "hunting"};
  auto set_type = [&](const std::string& t, const YAML::Node& at) {
    if (t == "run")
      st.type = SweepStudy::Type::run;
    else if (t == "modes")
      st.type = SweepStudy::Type::modes;
    else if (t == "critical_speed")
      st.type = SweepStudy::Type::critical_speed;
    else if (t == "hunting")
      st.type = SweepStudy::Type::hunting;
    else
      ctx.error(at, "study",
                "expected one of run, modes, critical_speed, hunting, got " + show(at));
  };
  if (!present(n)) {
    top.error_at("study", "missing: run, modes, critical_speed or hunting");
    return;
  }
  if (n.IsScalar()) {
    set_type(n.Scalar(), n);
    if (st.type == SweepStudy::Type::critical_speed || st.type == SweepStudy::Type::hunting)
      ctx.error(n, "study",
                "a " + n.Scalar() + " study needs its speed range: study: {type: " + n.Scalar() +
                    ", from: \"20 m/s\", to: \"120 m/s\"}");
    return;
  }
  ConfigNode s(n, "study", ctx);
  const auto type = s.string("type", true, types);
  if (!type) {
    s.finish();
    return;
  }
  set_type(*type, s.raw("type"));
  const bool ranged =
      st.type == SweepStudy::Type::critical_speed || st.type == SweepStudy::Type::hunting;
  if (ranged) {
    const auto from = s.quantity("from", "m/s", true);
    const auto to = s.quantity("to", "m/s", true);
    if (from && to) {
      st.from = *from;
      st.to = *to;
      if (!(*from > 0.0 && *to > *from))
        s.error_at("to", "needs 0 < from < to (m/s), got from " + format_number(*from) + ", to " +
                             format_number(*to));
    }
  }
  if (st.type == SweepStudy::Type::critical_speed) {
    st.steps = static_cast<int>(s.integer("steps", false, 1, 100000).value_or(200));
    st.rel_tol = s.number("rel_tol", false).value_or(1e-7);
    if (!(st.rel_tol > 0.0 && st.rel_tol < 0.1))
      s.error_at("rel_tol", "must be in (0, 0.1), got " + format_number(st.rel_tol));
  }
  if (st.type == SweepStudy::Type::hunting) {
    st.method = s.string("method", false, {"bisection", "bifurcation"}).value_or("bisection");
    st.count = static_cast<int>(s.integer("count", false, 2, 10000).value_or(9));
    if (auto ch = s.string_list("channels", false)) {
      if (ch->empty())
        s.error_at("channels", "needs at least one channel");
      else
        st.channels = *ch;
    }
    st.settle = s.quantity_or("settle", "s", 20.0);
    st.measure = s.quantity_or("measure", "s", 5.0);
    if (st.settle < 0.0) s.error_at("settle", "must be >= 0 s");
    if (!(st.measure > 0.0)) s.error_at("measure", "must be > 0 s");
    st.survival = s.number("survival", false).value_or(0.5);
    if (!(st.survival > 0.0 && st.survival < 1.0))
      s.error_at("survival", "must be in (0, 1), got " + format_number(st.survival));
    st.disturbance = s.string("disturbance", false).value_or("5 mm");
  }
  s.finish();
}

// Reads `axes:` into axes (values as override texts) and their marks.
void read_axes(ConfigNode& top, std::vector<sweep::Axis>& axes,
               std::vector<std::vector<SweepConfig::Where>>& marks, ConfigContext& ctx) {
  const YAML::Node list = top.raw("axes");
  if (!present(list)) {
    top.error_at("axes",
                 "missing: a grid sweep needs axes, e.g. axes: [{key: speed, values: "
                 "[\"20 m/s\", \"25 m/s\"]}]");
    return;
  }
  if (!list.IsSequence() || list.size() == 0) {
    ctx.error(list, "axes", "expected a non-empty list of axes, got " + show(list));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "axes[" + std::to_string(i) + "]";
    ConfigNode a(list[i], path, ctx);
    sweep::Axis axis;
    std::vector<SweepConfig::Where> where;
    axis.key = a.string("key", true).value_or("");
    const YAML::Node values = a.raw("values");
    const bool has_from = a.has("from"), has_to = a.has("to"), has_count = a.has("count");
    const bool ranged = has_from || has_to || has_count;
    if (present(values) && ranged) {
      a.error_at("values", "give either values: [...] or from/to/count, not both");
    } else if (present(values)) {
      if (!values.IsSequence() || values.size() == 0) {
        a.error_at("values", "expected a non-empty list of values, got " + show(values));
      } else {
        for (std::size_t k = 0; k < values.size(); ++k) {
          axis.values.push_back(value_text(values[k]));
          where.push_back(where_of(values[k]));
        }
      }
    } else if (ranged) {
      const auto from = a.string("from", true);
      const auto to = a.string("to", true);
      const auto count = a.integer("count", true, 1, 1000000);
      if (from && to && count) {
        const auto f = split_quantity(*from);
        if (!f) {
          a.error_at("from", "expected a number with an optional unit, got '" + *from + "'");
        } else {
          try {
            const double t = convert(*to, f->second);  // `to` in the unit of `from`
            for (double v : sweep::linspace(f->first, t, static_cast<int>(*count))) {
              axis.values.push_back(number_text(v, f->second));
              where.push_back(where_of(a.raw("from")));
            }
          } catch (const UnitError& e) {
            a.error_at("to", std::string(e.what()) + " (the unit of `from`)");
          }
        }
      }
    } else {
      a.error_at("values", "missing: give values: [...] or from, to and count");
    }
    a.finish();
    axes.push_back(std::move(axis));
    marks.push_back(std::move(where));
  }
}

}  // namespace

const char* to_string(SweepStudy::Type t) {
  switch (t) {
    case SweepStudy::Type::run:
      return "run";
    case SweepStudy::Type::modes:
      return "modes";
    case SweepStudy::Type::critical_speed:
      return "critical_speed";
    case SweepStudy::Type::hunting:
      return "hunting";
  }
  return "?";
}

std::string SweepStudy::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "study " << to_string(type);
  if (type == Type::critical_speed)
    s << " from " << from << " to " << to << " steps " << steps << " rel_tol " << rel_tol;
  if (type == Type::hunting) {
    s << " method " << method << " from " << from << " to " << to << " count " << count
      << " settle " << settle << " measure " << measure << " survival " << survival
      << " disturbance " << disturbance << " channels";
    for (const auto& c : channels) s << " " << c;
  }
  return s.str();
}

std::vector<std::string> SweepConfig::metric_names() const {
  std::vector<std::string> n = {"speed"};
  switch (study.type) {
    case SweepStudy::Type::run:
      for (const auto& m : summary) n.push_back(m.name());
      break;
    case SweepStudy::Type::modes:
      n.insert(n.end(), {"min_damping_ratio", "least_damped_frequency_hz", "max_real_part"});
      break;
    case SweepStudy::Type::critical_speed:
      n.push_back("linear_critical_speed");
      break;
    case SweepStudy::Type::hunting:
      if (study.method == "bisection")
        n.insert(n.end(), {"nonlinear_critical_speed", "bracket_low", "linear_critical_speed",
                           "limit_cycle_amplitude"});
      else
        n.insert(n.end(), {"lowest_sustained_speed", "linear_critical_speed"});
      break;
  }
  return n;
}

std::vector<std::string> SweepConfig::metric_units() const {
  std::vector<std::string> u = {"m/s"};
  switch (study.type) {
    case SweepStudy::Type::run:
      for (std::size_t k = 0; k < summary.size(); ++k)
        u.push_back(k < summary_units.size() ? summary_units[k] : "");
      break;
    case SweepStudy::Type::modes:
      u.insert(u.end(), {"", "Hz", "1/s"});
      break;
    case SweepStudy::Type::critical_speed:
      u.push_back("m/s");
      break;
    case SweepStudy::Type::hunting:
      if (study.method == "bisection")
        u.insert(u.end(), {"m/s", "m/s", "m/s", ""});
      else
        u.insert(u.end(), {"m/s", "m/s"});
      break;
  }
  return u;
}

namespace {

// "path hash\n" when `value`, relative to `dir`, names a regular file; "" otherwise.
std::string file_hash_line(const std::string& value, const fs::path& dir) {
  if (value.empty() || value.size() > 4096 || value.find('\n') != std::string::npos) return "";
  std::error_code ec;
  const fs::path p = fs::path(value).is_absolute() ? fs::path(value) : dir / value;
  if (!fs::is_regular_file(p, ec)) return "";
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return p.lexically_normal().string() + " " + sweep::fingerprint(ss.str()) + "\n";
}

void hash_referenced(const YAML::Node& n, const fs::path& dir, std::string& out, int depth) {
  if (depth > 64) return;
  if (n.IsScalar()) {
    out += file_hash_line(n.Scalar(), dir);
  } else if (n.IsSequence()) {
    for (const auto& item : n) hash_referenced(item, dir, out, depth + 1);
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      // Outputs are written by the runs, not read: a previous run file must not count.
      if (depth == 0 && kv.first.Scalar() == "output") continue;
      hash_referenced(kv.second, dir, out, depth + 1);
    }
  }
}

}  // namespace

std::string SweepConfig::fingerprint(const sweep::Case& c) const {
  std::ostringstream s;
  s.precision(17);
  s << base_text << "\n--\n" << referenced_files;
  const fs::path base_dir = fs::path(base_file).parent_path();
  const std::vector<std::string> case_overrides = c.overrides();
  for (const auto* list : {&common_overrides, &case_overrides})
    for (const auto& o : *list)
      if (const auto eq = o.find('='); eq != std::string::npos)
        s << file_hash_line(o.substr(eq + 1), base_dir);
  s << "\n--\n" << study.describe() << "\nsummary";
  for (const auto& m : summary) s << " " << m.name();
  s << " from " << summary_from << " runs " << write_runs << "\n";
  for (const auto& o : common_overrides) s << o << "\n";
  for (const auto& o : c.overrides()) s << o << "\n";
  s << c.name;
  return sweep::fingerprint(s.str());
}

SweepConfig parse_sweep_config(const std::string& text, const std::string& name,
                               const std::vector<std::string>& overrides) {
  SweepConfig sc;
  sc.file = name;
  sc.text = text;
  ConfigContext ctx(name);
  YAML::Node root = load_yaml(text, name);
  ConfigNode top(root, "", ctx);
  top.string("description", false);
  const fs::path dir = fs::path(name).has_parent_path() ? fs::path(name).parent_path() : ".";

  if (const auto base = top.string("base", true)) {
    const fs::path p = fs::path(*base).is_absolute() ? fs::path(*base) : dir / *base;
    sc.base_file = p.lexically_normal().string();
    const YAML::Mark m = top.raw("base").Mark();
    try {
      sc.base_text = read_text(sc.base_file, {name, m.line + 1, m.column + 1, "base", ""});
      try {
        hash_referenced(YAML::Load(sc.base_text), p.parent_path(), sc.referenced_files, 0);
      } catch (const YAML::Exception&) {
        // Reported when the cases are built from the base config.
      }
    } catch (const InputError& e) {
      ctx.error(top.raw("base"), "base", e.diagnostics().front().message);
    }
  }

  // Common overrides: the file's `set:` mapping, then the command line.
  if (const YAML::Node set = top.raw("set"); present(set)) {
    if (!set.IsMap()) {
      ctx.error(set, "set", "expected a mapping key.path: value, got " + show(set));
    } else {
      for (const auto& kv : set) {
        const std::string key = kv.first.Scalar();
        sc.common_overrides.push_back(key + "=" + value_text(kv.second));
        sc.origins[{-1, key}] = where_of(kv.second);
      }
    }
  }
  sc.common_overrides.insert(sc.common_overrides.end(), overrides.begin(), overrides.end());

  read_study(top, sc.study, ctx);

  const std::string mode = top.string("mode", false, {"grid", "list"}).value_or("grid");
  std::vector<sweep::Axis> axes;
  std::vector<std::vector<SweepConfig::Where>> marks;
  if (mode == "grid") {
    if (present(top.raw("cases")))
      top.error_at("cases", "cases: belongs to mode: list; a grid sweep takes axes:");
    read_axes(top, axes, marks, ctx);
    bool ok = !axes.empty();
    std::size_t total = 1;
    for (const auto& a : axes) {
      ok = ok && !a.values.empty() && !a.key.empty();
      total *= std::max<std::size_t>(a.values.size(), 1);
    }
    if (ok && total > 1000000) top.error_at("axes", "more than 1e6 cases; split the sweep");
    if (ok && total <= 1000000) {
      sc.cases = sweep::grid(axes);
      // Case k takes value (k / stride_a) % size_a of axis a (the last axis fastest).
      for (const auto& c : sc.cases) {
        std::size_t stride = 1;
        for (std::size_t a = axes.size(); a-- > 0;) {
          const std::size_t v =
              (static_cast<std::size_t>(c.index) / stride) % axes[a].values.size();
          sc.origins[{c.index, axes[a].key}] = marks[a][v];
          stride *= axes[a].values.size();
        }
      }
    }
  } else {
    if (present(top.raw("axes")))
      top.error_at("axes", "axes: belong to mode: grid; a list sweep takes cases:");
    const YAML::Node list = top.raw("cases");
    if (!present(list) || !list.IsSequence() || list.size() == 0) {
      top.error_at("cases", "a list sweep needs cases: [{speed: \"20 m/s\", ...}, ...]");
    } else {
      std::vector<sweep::ListedCase> listed;
      std::vector<std::vector<std::pair<std::string, SweepConfig::Where>>> where;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node item = list[i];
        const std::string path = "cases[" + std::to_string(i) + "]";
        sweep::ListedCase lc;
        where.emplace_back();
        if (!item.IsMap() || item.size() == 0) {
          ctx.error(item, path, "expected a mapping key.path: value, got " + show(item));
          listed.push_back(lc);
          continue;
        }
        for (const auto& kv : item) {
          const std::string key = kv.first.Scalar();
          if (key == "name") {
            lc.label = value_text(kv.second);
            continue;
          }
          lc.settings.push_back({key, value_text(kv.second)});
          where.back().push_back({key, where_of(kv.second)});
        }
        if (lc.settings.empty()) ctx.error(item, path, "sets nothing");
        listed.push_back(std::move(lc));
      }
      sc.cases = sweep::listed(listed);
      for (std::size_t i = 0; i < where.size(); ++i)
        for (const auto& [key, w] : where[i]) sc.origins[{static_cast<int>(i), key}] = w;
    }
  }
  for (const auto& c : sc.cases)
    for (const auto& s : c.settings)
      if (std::find(sc.keys.begin(), sc.keys.end(), s.key) == sc.keys.end())
        sc.keys.push_back(s.key);

  if (auto summary = top.string_list("summary", false)) {
    if (sc.study.type != SweepStudy::Type::run)
      top.error_at("summary", std::string("summary metrics are for study: run; a ") +
                                  to_string(sc.study.type) + " study has its own metrics");
    for (std::size_t i = 0; i < summary->size(); ++i) {
      try {
        sc.summary.push_back(sweep::parse_metric((*summary)[i]));
      } catch (const Error& e) {
        const YAML::Node item = top.raw("summary")[i];
        ctx.error(item, "summary[" + std::to_string(i) + "]", e.what());
      }
    }
  }
  sc.summary_from = top.quantity_or("summary_from", "s", -1e300);

  sc.folder = fs::path(name).stem().string();
  if (auto out = top.child("output", false)) {
    sc.folder = out->string("folder", false).value_or(sc.folder);
    if (sc.folder.empty()) out->error_at("folder", "must not be empty");
    sc.write_runs = out->boolean("runs", false).value_or(true);
    out->finish();
  }
  sc.threads = static_cast<int>(top.integer("threads", false, 1, 4096).value_or(1));
  top.finish();
  ctx.throw_if_any();
  return sc;
}

SweepConfig load_sweep_config(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_text(path, {path, 0, 0, "", ""});
  return parse_sweep_config(text, path, overrides);
}

RunConfig case_run_config(const SweepConfig& sc, const sweep::Case& c) {
  std::vector<std::string> ov = sc.common_overrides;
  for (const auto& o : c.overrides()) ov.push_back(o);
  try {
    return parse_run_config(sc.base_text, sc.base_file, ov);
  } catch (const InputError& e) {
    std::vector<Diagnostic> out;
    for (Diagnostic d : e.diagnostics()) {
      if (d.file.rfind("--set ", 0) == 0) {
        const std::string key = d.file.substr(6);
        auto it = sc.origins.find({c.index, key});
        if (it == sc.origins.end()) it = sc.origins.find({-1, key});
        if (it != sc.origins.end()) {
          d.file = sc.file;
          d.line = it->second.line;
          d.column = it->second.column;
        }
      }
      d.message = "case " + c.name + ": " + d.message;
      out.push_back(std::move(d));
    }
    throw InputError(out);
  }
}

std::vector<RunConfig> build_cases(SweepConfig& sc) {
  std::vector<RunConfig> configs;
  configs.reserve(sc.cases.size());
  std::vector<Diagnostic> problems;
  constexpr std::size_t kMaxListed = 50;
  sc.summary_units.assign(sc.summary.size(), "");
  for (const auto& c : sc.cases) {
    if (problems.size() >= kMaxListed) break;
    try {
      RunConfig rc = case_run_config(sc, c);
      const Model& m = *rc.model;
      auto unit_of = [&](const std::string& ch) -> std::optional<std::string> {
        for (const Layout* l : {&m.state_layout(), &m.output_layout()}) {
          const long i = l->find(ch);
          if (i >= 0) return (*l)[static_cast<std::size_t>(i)].unit;
        }
        const auto names = m.input_layout().names();
        for (std::size_t i = 0; i < names.size(); ++i)
          if (names[i] == ch) return m.input_layout()[i].unit;
        return std::nullopt;
      };
      auto all_channels = [&] {
        std::vector<std::string> all = m.state_layout().names();
        for (const auto& n : m.output_layout().names()) all.push_back(n);
        for (const auto& n : m.input_layout().names()) all.push_back(n);
        return all;
      };
      auto check = [&](const std::string& ch, const std::string& key) {
        if (unit_of(ch)) return;
        std::string msg = "case " + c.name + ": the " + m.type_name() +
                          " model has no state, output or input '" + ch + "'";
        const std::string near = closest_match(ch, all_channels());
        if (!near.empty()) msg += " (did you mean '" + near + "'?)";
        problems.push_back({sc.file, 0, 0, key, msg});
      };
      for (std::size_t k = 0; k < sc.summary.size(); ++k) {
        check(sc.summary[k].channel, "summary[" + std::to_string(k) + "]");
        if (auto u = unit_of(sc.summary[k].channel)) sc.summary_units[k] = *u;
      }
      if (sc.study.type == SweepStudy::Type::hunting)
        for (const auto& ch : sc.study.channels) check(ch, "study.channels");
      configs.push_back(std::move(rc));
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) problems.push_back(d);
    }
  }
  if (!problems.empty()) {
    // The same problem in many cases (a typo on an axis) is listed once, with the case count.
    std::vector<Diagnostic> unique;
    std::vector<int> repeats;
    auto without_case = [](const Diagnostic& d) {
      const auto colon =
          d.message.rfind("case ", 0) == 0 ? d.message.find(": ") : std::string::npos;
      return colon == std::string::npos ? d.message : d.message.substr(colon + 2);
    };
    for (const auto& d : problems) {
      bool seen = false;
      for (std::size_t k = 0; k < unique.size() && !seen; ++k) {
        const Diagnostic& u = unique[k];
        if (u.file == d.file && u.line == d.line && u.column == d.column && u.key == d.key &&
            without_case(u) == without_case(d)) {
          ++repeats[k];
          seen = true;
        }
      }
      if (!seen) {
        unique.push_back(d);
        repeats.push_back(0);
      }
    }
    for (std::size_t k = 0; k < unique.size(); ++k)
      if (repeats[k] > 0)
        unique[k].message += " (and the same in " + std::to_string(repeats[k]) + " more case" +
                             (repeats[k] == 1 ? ")" : "s)");
    if (unique.size() > kMaxListed) unique.resize(kMaxListed);
    throw InputError(unique);
  }
  return configs;
}

}  // namespace vdsim::io
