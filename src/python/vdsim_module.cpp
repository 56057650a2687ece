// vdsim._vdsim: the engine as a Python extension (pybind11). The presentation (Result, Table,
// the exception classes) is in vdsim/__init__.py; this file converts and calls the same library
// functions as the CLI (io::load_run_config, simulate, the studies in src/studies), so there is
// no second implementation of anything.
//
// Every call that runs the engine releases the GIL. run() polls Python's signal handlers from
// the simulation's per-sample progress hook (at most every 20 ms, taking the GIL only then):
// Ctrl-C sets Python's own flag (its SIGINT handler), PyErr_CheckSignals() raises
// KeyboardInterrupt there, and the run stops at the next sample through the same interrupt flag
// the CLI's SIGINT handler sets, so the result (and the HDF5 file) is marked interrupted. No
// second signal handler is installed.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "analysis/linearise.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "core/version.hpp"
#include "io/hdf5_recorder.hpp"
#include "io/iri_file.hpp"
#include "io/model_factory.hpp"
#include "io/profile_files.hpp"
#include "io/profile_geometry_config.hpp"
#include "io/profile_reader.hpp"
#include "io/run_config.hpp"
#include "python/callback_profile.hpp"
#include "python/memory_recorder.hpp"
#include "sim/simulation.hpp"
#include "studies/hunting_study.hpp"
#include "studies/linear_studies.hpp"

namespace py = pybind11;

namespace vdsim::python {

namespace {

// A loaded config: immutable once built, shared by every call on it.
struct Config {
  std::shared_ptr<const io::RunConfig> rc;
};

// A vector's storage handed to NumPy without a copy (the capsule frees it with the array).
py::array_t<double> to_array(std::vector<double>&& v, std::vector<py::ssize_t> shape) {
  if (v.empty()) return py::array_t<double>(shape);  // nothing to own
  auto* p = new std::vector<double>(std::move(v));
  py::capsule owner(p, [](void* q) { delete static_cast<std::vector<double>*>(q); });
  return py::array_t<double>(shape, p->data(), owner);
}

py::array_t<double> matrix(const Matrix& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto v = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) v(i, j) = m(i, j);
  return a;
}

template <class C>
py::dict channels(const std::vector<C>& c) {
  std::vector<std::string> names, units;
  for (const auto& x : c) {
    names.push_back(x.name);
    units.push_back(x.unit);
  }
  py::dict d;
  d["names"] = names;
  d["units"] = units;
  return d;
}

py::dict table(const ResultTable& t) {
  std::vector<double> flat;
  // As write_tables_h5 stores it: a short row is padded with NaN.
  for (const auto& r : t.rows)
    for (std::size_t j = 0; j < t.columns.size(); ++j) flat.push_back(j < r.size() ? r[j] : NAN);
  py::dict d;
  d["title"] = t.title;
  d["columns"] = t.columns;
  d["units"] = t.units;
  d["data"] = to_array(std::move(flat), {static_cast<py::ssize_t>(t.rows.size()),
                                         static_cast<py::ssize_t>(t.columns.size())});
  d["text_column"] = t.text_column;
  d["row_text"] = t.row_text;
  d["notes"] = t.notes;
  return d;
}

Config load(const std::string& path, const std::vector<std::string>& overrides) {
  auto rc = std::make_shared<io::RunConfig>(io::load_run_config(path, overrides));
  return {std::move(rc)};
}

Config loads(const std::string& text, const std::string& name,
             const std::vector<std::string>& overrides) {
  auto rc = std::make_shared<io::RunConfig>(io::parse_run_config(text, name, overrides));
  return {std::move(rc)};
}

py::dict config_info(const Config& c) {
  const io::RunConfig& rc = *c.rc;
  const Model& m = *rc.model;
  py::dict d;
  d["file"] = rc.file;
  d["text"] = rc.text;
  d["overrides"] = rc.overrides;
  d["model_type"] = m.type_name();
  d["speed"] = rc.speed;
  d["states"] = channels(m.state_layout().channels());
  d["outputs"] = channels(m.output_layout().channels());
  d["inputs"] = channels(m.input_layout().channels());
  d["resolved_parameters"] = rc.resolved_parameters;
  d["t_start"] = rc.settings.t_start;
  d["t_end"] = rc.settings.t_end;
  d["output_interval"] = rc.settings.output_interval;
  d["track"] = rc.excitation->describe();
  return d;
}

// run(): returns (result dict, the Python exception to raise or None).
py::tuple run(const Config& c, const std::string& output, bool force, const py::dict& profiles) {
  const io::RunConfig& rc = *c.rc;
  std::shared_ptr<Excitation> excitation = rc.excitation;
  std::vector<std::shared_ptr<CallbackProfile>> callbacks;
  RunDescription d = io::run_description(rc);
  if (!profiles.empty()) {
    excitation = std::make_shared<Excitation>(*rc.excitation);
    for (auto [k, v] : profiles) {
      auto p = v.cast<std::shared_ptr<CallbackProfile>>();
      excitation->set(k.cast<std::string>(), p);
      callbacks.push_back(p);
    }
    d.attributes["track"] = excitation->describe();
  }

  MemoryRecorder memory;
  RecorderFanout recorders;
  recorders.add(memory);
  std::unique_ptr<Hdf5Recorder> h5;
  if (!output.empty()) {
    h5 = std::make_unique<Hdf5Recorder>(output, Hdf5RecorderOptions{.overwrite = force});
    recorders.add(*h5);
  }

  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> pending;
  auto last_poll = std::chrono::steady_clock::now();
  {
    py::gil_scoped_release nogil;
    const auto progress = [&](double, double, double) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_poll < std::chrono::milliseconds(20)) return;
      last_poll = now;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        pending.emplace();  // takes the raised exception (KeyboardInterrupt for Ctrl-C)
        stop.store(true);
      }
    };
    simulate(*rc.model, *excitation, rc.initial_state, rc.settings, recorders, std::move(d), &stop,
             progress);
    h5.reset();  // closes (renames .part) before Python looks at the file
  }
  for (const auto& p : callbacks)
    if (auto e = p->take_error(); e && !pending) pending = std::move(e);

  const RunSummary& s = memory.summary;
  const auto n = static_cast<py::ssize_t>(memory.time.size());
  py::dict r;
  r["model_type"] = memory.run.model_type;
  r["speed"] = memory.run.speed;
  r["integrator"] = memory.run.integrator;
  r["time"] = to_array(std::move(memory.time), {n});
  const auto group = [&](std::vector<double>&& v, const std::vector<Channel>& ch) {
    py::dict g = channels(ch);
    g["data"] = to_array(std::move(v), {n, static_cast<py::ssize_t>(ch.size())});
    return g;
  };
  r["states"] = group(std::move(memory.states), memory.run.states);
  r["outputs"] = group(std::move(memory.outputs), memory.run.outputs);
  r["inputs"] = group(std::move(memory.inputs), memory.run.inputs);
  py::dict ev;
  const auto ne = static_cast<py::ssize_t>(memory.event_time.size());
  ev["time"] = to_array(std::move(memory.event_time), {ne});
  ev["name"] = memory.event_name;
  ev["direction"] = memory.event_direction;
  r["events"] = ev;
  r["status"] = to_string(s.status);
  r["stop_reason"] = s.stop_reason;
  r["t_start"] = s.t_start;
  r["t_end"] = s.t_end;
  r["t_reached"] = s.t_reached;
  r["samples"] = s.samples;
  r["wall_time"] = s.wall_time;
  py::dict st;
  st["steps"] = s.statistics.steps;
  st["rhs_evaluations"] = s.statistics.rhs_evaluations;
  st["jacobian_evaluations"] = s.statistics.jacobian_evaluations;
  st["error_test_failures"] = s.statistics.error_test_failures;
  st["nonlinear_iterations"] = s.statistics.nonlinear_iterations;
  st["nonlinear_convergence_failures"] = s.statistics.nonlinear_convergence_failures;
  st["restarts"] = s.statistics.restarts;
  st["last_step"] = s.statistics.last_step;
  st["last_order"] = s.statistics.last_order;
  r["statistics"] = st;
  r["output"] = output;
  py::object exc = py::none();
  if (pending) exc = pending->value();
  return py::make_tuple(r, exc);
}

py::dict linearise_model(const Config& c, std::optional<double> speed) {
  std::unique_ptr<Model> other;
  const Model* m = c.rc->model.get();
  Linearisation lin;
  {
    py::gil_scoped_release nogil;
    if (speed) {
      other = c.rc->model_at_speed(*speed);
      m = other.get();
    }
    lin = linearise_at_rest(*m);
  }
  py::dict d;
  d["A"] = matrix(lin.A);
  d["B"] = matrix(lin.B);
  d["C"] = matrix(lin.C);
  d["D"] = matrix(lin.D);
  d["states"] = channels(m->state_layout().channels());
  d["inputs"] = channels(m->input_layout().channels());
  d["outputs"] = channels(m->output_layout().channels());
  d["speed"] = m->speed();
  d["equilibrium_residual"] = lin.equilibrium_residual;
  return d;
}

std::string provenance(const Config& c) {
  return "config " + c.rc->file + ", model " + c.rc->model->type_name();
}

py::tuple modes(const Config& c, const std::vector<double>& speeds) {
  std::optional<ModesStudy> s;
  {
    py::gil_scoped_release nogil;
    s = modes_study(c.rc->model_at_speed, speeds);
  }
  s->modes.notes.push_back(provenance(c));
  s->crossings_table.notes.push_back(provenance(c));
  return py::make_tuple(table(s->modes), table(s->crossings_table));
}

py::tuple critical_speed(const Config& c, const std::vector<double>& speeds) {
  std::optional<CriticalSpeedStudy> s;
  {
    py::gil_scoped_release nogil;
    s = critical_speed_study(*c.rc->model, c.rc->model_at_speed, speeds);
  }
  s->crossings_table.notes.push_back(provenance(c));
  return py::make_tuple(s->speed, table(s->crossings_table), table(s->summary));
}

py::dict frf(const Config& c, const std::string& input, const std::vector<std::string>& outputs,
             const std::vector<double>& frequencies, const std::string& phase_text) {
  double phase = 0.0;
  if (!phase_text.empty()) {
    try {
      phase = convert(phase_text, "rad");
    } catch (const Error& e) {
      throw InputError({{"frf", 0, 0, "phase",
                         "'" + phase_text + "': " + e.what() + " (an angle, e.g. \"-90 deg\")"}});
    }
  }
  std::optional<ResultTable> t;
  {
    py::gil_scoped_release nogil;
    t = frf_study(*c.rc->model, input, outputs, frequencies, phase, phase_text);
  }
  t->notes.push_back(provenance(c));
  return table(*t);
}

py::dict hunting(const Config& c, const std::vector<double>& speeds, const std::string& mode,
                 const std::vector<std::string>& channel_names, double settle, double measure,
                 double survival, double sustain, const std::string& disturbance,
                 const std::string& disturbed_state) {
  const io::RunConfig& rc = *c.rc;
  HuntingSettings s;
  if (!channel_names.empty()) s.channels = channel_names;
  s.settle = settle;
  s.measure = measure;
  s.survival_fraction = survival;
  s.sustain_ratio = sustain;
  s.simulation = rc.settings;
  s.initial_state = rc.initial_state;
  std::optional<HuntingStudy> h;
  {
    py::gil_scoped_release nogil;
    h = hunting_study(*rc.model, rc.model_at_speed, speeds, s,
                      {mode, disturbance, disturbed_state});
  }
  py::dict d;
  for (std::size_t i = 0; i < h->tables.size(); ++i) d[py::str(h->names[i])] = table(h->tables[i]);
  return d;
}

py::dict iri(const std::string& file, double segment, double dx,
             const std::vector<std::string>& columns, const std::string& elevation_unit,
             std::optional<double> origin, bool astm_init, const std::string& dataset) {
  io::IriFileOptions o;
  o.file = file;
  o.segment = segment;
  o.dx = dx;
  o.columns = columns;
  o.elevation_unit = elevation_unit;
  o.origin = origin;
  o.astm_init = astm_init;
  o.dataset = dataset;
  std::optional<io::IriFileResult> r;
  {
    py::gil_scoped_release nogil;
    r = io::iri_of_file(o);
  }
  py::dict d;
  d["table"] = table(r->table);
  py::dict overall, mean_rs;
  for (std::size_t c = 0; c < r->channels.size(); ++c) {
    overall[py::str(r->channels[c])] = r->results[c].iri;
    mean_rs[py::str(r->channels[c])] = r->results[c].mean_rs;
  }
  d["iri"] = overall;
  d["mean_rs"] = mean_rs;
  d["dx"] = r->results.front().dx;
  d["origin"] = r->results.front().origin;
  d["slope_base"] = r->results.front().slope_base;
  return d;
}

// A profile file as `vdsim profile inspect` reads it: distance first, every channel in SI.
py::dict read_profile(const std::string& file, const std::string& dataset) {
  std::optional<io::ProfileTable> t;
  {
    py::gil_scoped_release nogil;
    t = io::is_hdf5_path(file) ? io::read_profile_hdf5(file, dataset) : io::read_profile_csv(file);
  }
  const auto n = static_cast<py::ssize_t>(t->columns.empty() ? 0 : t->columns[0].size());
  std::vector<double> flat;
  flat.reserve(static_cast<std::size_t>(n) * t->columns.size());
  for (py::ssize_t i = 0; i < n; ++i)
    for (const auto& c : t->columns) flat.push_back(c[static_cast<std::size_t>(i)]);
  std::vector<std::string> units;
  units.assign(t->names.size(), "m");
  py::dict d;
  d["names"] = t->names;
  d["units"] = units;  // SI after reading (the file's own units are in "file_units")
  d["file_units"] = t->units;
  d["data"] = to_array(std::move(flat), {n, static_cast<py::ssize_t>(t->columns.size())});
  return d;
}

py::list models() {
  py::list l;
  for (const auto& t : io::model_types()) {
    py::dict d;
    d["name"] = t.name;
    d["summary"] = t.summary;
    // True where the type needs a positive speed (SpeedRule::positive), as `vdsim models` says.
    d["needs_speed"] = t.speed.rule == SpeedRule::positive;
    l.append(d);
  }
  return l;
}

std::string parameters(const std::string& type) {
  const std::string text = io::describe_model_parameters(type);
  if (text.empty())
    throw InputError({{"vdsim.parameters", 0, 0, "type",
                       "unknown model type '" + type + "'; vdsim.models() lists them"}});
  return text;
}

// `vdsim contact`: the spec from a file (is_text false) or YAML text named `name`, the same
// io::contact_study the CLI prints and writes.
py::dict contact_tables(const std::string& source, bool is_text, const std::string& name,
                        const std::vector<std::string>& overrides) {
  const io::ProfileGeometrySpec spec = is_text ? io::parse_contact_spec(source, name, overrides)
                                               : io::load_contact_spec(source, overrides);
  std::optional<io::ContactStudy> st;
  {
    py::gil_scoped_release nogil;
    const contact::WheelRailPair pair(spec.wheel, spec.rail, spec.settings);
    st = io::contact_study(pair, spec.shifts);
  }
  const std::string from = (is_text ? name : source) + ": " + spec.wheel.origin + " on " +
                           spec.rail.origin + " (left wheel; SI units)";
  st->shifts.notes.push_back(from);
  st->conicity.notes.push_back(from);
  const auto& L = st->sweep[st->centre].left.equivalent;
  py::dict c;
  c["rolling_radius"] = L.rolling_radius;                  // m
  c["s_wheel"] = L.s_wheel;                                // m
  c["contact_angle"] = L.angle;                            // rad
  c["contact_half_distance"] = st->contact_half_distance;  // m
  c["normal_force"] = L.normal_force;                      // N
  c["a"] = L.a;                                            // m
  c["b"] = L.b;                                            // m
  c["c11"] = L.c11;
  c["c22"] = L.c22;
  c["c23"] = L.c23;
  c["kg"] = st->kg;                      // N/m
  c["kg_potential"] = st->kg_potential;  // N/m
  c["k_psi"] = st->k_psi;                // N m/rad
  c["tan_gamma_e_3mm"] = st->tan_gamma_e_3mm;
  py::dict d;
  d["shifts"] = table(st->shifts);
  d["conicity"] = table(st->conicity);
  d["centred"] = c;
  d["wheel"] = spec.wheel.origin;
  d["rail"] = spec.rail.origin;
  return d;
}

}  // namespace

}  // namespace vdsim::python

PYBIND11_MODULE(_vdsim, m) {
  using namespace vdsim;
  using namespace vdsim::python;
  m.doc() = "vdsim engine (see the vdsim package for the documented interface)";
  m.attr("version") = vdsim::version;

  // Exceptions: the classes live in vdsim/__init__.py (attributes file, line, column, key,
  // message), looked up when one is raised (the package is imported by then).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const py::object input_error_class = py::module_::import("vdsim").attr("InputError");
      py::list problems;
      for (const auto& d : e.diagnostics())
        problems.append(py::make_tuple(d.file, d.line, d.column, d.key, d.message));
      py::object exc = input_error_class(e.what(), problems);
      PyErr_SetObject(input_error_class.ptr(), exc.ptr());
    } catch (const Error& e) {
      const py::object error_class = py::module_::import("vdsim").attr("Error");
      PyErr_SetString(error_class.ptr(), e.what());
    }
  });

  py::class_<Config>(m, "Config").def_property_readonly("info", &config_info);
  py::class_<CallbackProfile, std::shared_ptr<CallbackProfile>>(m, "CallbackProfile")
      .def_property_readonly("calls", &CallbackProfile::calls)
      .def("describe", &CallbackProfile::describe);

  m.def("load", &load, py::arg("path"), py::arg("overrides"));
  m.def("loads", &loads, py::arg("text"), py::arg("name"), py::arg("overrides"));
  m.def("run", &run, py::arg("config"), py::arg("output"), py::arg("force"), py::arg("profiles"));
  m.def("linearise", &linearise_model, py::arg("config"), py::arg("speed"));
  m.def("modes", &modes, py::arg("config"), py::arg("speeds"));
  m.def("critical_speed", &critical_speed, py::arg("config"), py::arg("speeds"));
  m.def("frf", &frf, py::arg("config"), py::arg("input"), py::arg("outputs"),
        py::arg("frequencies"), py::arg("phase"));
  m.def("hunting", &hunting, py::arg("config"), py::arg("speeds"), py::arg("mode"),
        py::arg("channels"), py::arg("settle"), py::arg("measure"), py::arg("survival"),
        py::arg("sustain"), py::arg("disturbance"), py::arg("disturbed_state"));
  m.def("iri", &iri, py::arg("file"), py::arg("segment"), py::arg("dx"), py::arg("columns"),
        py::arg("elevation_unit"), py::arg("origin"), py::arg("astm_init"), py::arg("dataset"));
  m.def("read_profile", &read_profile, py::arg("file"), py::arg("dataset"));
  m.def("contact", &contact_tables, py::arg("source"), py::arg("is_text"), py::arg("name"),
        py::arg("overrides"));
  m.def("models", &models);
  m.def("parameters", &parameters, py::arg("type"));
  m.def(
      "callback",
      [](py::function f, double step, const std::string& name) {
        return std::make_shared<CallbackProfile>(std::move(f), step, name);
      },
      py::arg("function"), py::arg("step"), py::arg("name"));
}
