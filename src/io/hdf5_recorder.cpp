#include "io/hdf5_recorder.hpp"

#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <limits>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/version.hpp"
#include "io/hdf5_util.hpp"

namespace vdsim {

using namespace h5detail;

namespace {

namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// /meta attribute names the recorder writes itself; RunDescription::attributes may not reuse
// them (the reader would see only one of the two).
const std::set<std::string>& reserved_meta_names() {
  static const std::set<std::string> names = {
      "vdsim_version",  "model_type",     "speed",          "config_file",
      "config_text",    "integrator",     "status",         "stop_reason",
      "t_start",        "t_end",          "t_reached",      "samples",
      "events",         "wall_time",      "created",        "solver",
      "last_state",     "speed_unit",     "t_start_unit",   "t_end_unit",
      "t_reached_unit", "wall_time_unit", "start_distance", "start_distance_unit"};
  return names;
}

// An extendible dataset whose rows are samples (or events): rank 1 for /time, rank 2 for the
// channel tables. Columns are fixed at creation.
struct Table {
  DatasetId ds;
  int rank = 1;
  hsize_t cols = 1;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

struct Hdf5Recorder::Impl {
  enum class State { constructed, begun, finished, broken };

  std::string path;
  std::string part;
  Options options;
  std::size_t block_rows = 0;  // rows buffered before a block is written
  State state = State::constructed;

  FileId file;
  GroupId meta;
  Table time, distance, states, outputs, inputs;
  Table ev_time, ev_name, ev_dir;

  // Row-major sample blocks: HDF5 stores rows contiguously, so a block is written as it is.
  std::vector<double> t_buf, s_buf, x_buf, y_buf, u_buf;
  double speed = 0.0, start_distance = 0.0;  // for /distance
  std::size_t rows_buffered = 0;
  std::size_t max_rows_buffered = 0;
  hsize_t rows_written = 0;

  std::vector<double> e_t;
  std::vector<std::string> e_name;
  std::vector<int> e_dir;
  hsize_t events_written = 0;

  Vector last_x;  // last sampled state, for a destructor-written summary
  double first_t = std::numeric_limits<double>::quiet_NaN();
  double last_t = std::numeric_limits<double>::quiet_NaN();

  std::string io_error;  // set when a block could not be written; later samples refuse

  // --- creation --------------------------------------------------------------------------

  Table make_table(hid_t loc, const char* name, int rank, hsize_t cols, hid_t file_type) {
    Table tb;
    tb.rank = rank;
    tb.cols = cols;
    const hsize_t dims[2] = {0, cols};
    // HDF5 wants chunk sizes >= 1 and <= a fixed maximum dimension, so a table with no
    // columns (a model without inputs) gets an unlimited column dimension too.
    const hsize_t maxdims[2] = {H5S_UNLIMITED, cols > 0 ? cols : H5S_UNLIMITED};
    const hsize_t chunk[2] = {static_cast<hsize_t>(options.chunk_rows), std::max<hsize_t>(cols, 1)};
    SpaceId space(H5Screate_simple(rank, dims, maxdims));
    PlistId dcpl(H5Pcreate(H5P_DATASET_CREATE));
    if (!space || !dcpl || H5Pset_chunk(dcpl.get(), rank, chunk) < 0)
      fail(part, std::string("setting up dataset '") + name + "'");
    if (options.deflate > 0 && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
      // Shuffle groups the bytes of each double by significance, which is what lets deflate
      // find the redundancy in slowly varying signals.
      if (H5Pset_shuffle(dcpl.get()) < 0 ||
          H5Pset_deflate(dcpl.get(), static_cast<unsigned>(options.deflate)) < 0)
        fail(part, std::string("setting compression for '") + name + "'");
    }
    // One chunk must fit the chunk cache, or every partial-block write would read, inflate and
    // rewrite it from disk.
    const std::size_t chunk_bytes =
        static_cast<std::size_t>(chunk[0]) * static_cast<std::size_t>(rank == 2 ? chunk[1] : 1) * 8;
    PlistId dapl(H5Pcreate(H5P_DATASET_ACCESS));
    if (!dapl || H5Pset_chunk_cache(dapl.get(), 521,
                                    std::max<std::size_t>(chunk_bytes * 2, 1 << 20), 1.0) < 0)
      fail(part, std::string("setting the chunk cache for '") + name + "'");
    tb.ds = DatasetId(
        H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), dapl.get()));
    if (!tb.ds) fail(part, std::string("creating dataset '") + name + "'");
    return tb;
  }

  void describe_columns(const Table& tb, const std::vector<Channel>& chans) {
    std::vector<std::string> names, units, descriptions;
    bool any_description = false;
    for (const auto& c : chans) {
      names.push_back(c.name);
      units.push_back(c.unit);
      descriptions.push_back(c.description);
      any_description = any_description || !c.description.empty();
    }
    write_attr(tb.ds.get(), "names", names, part);
    write_attr(tb.ds.get(), "units", units, part);
    if (any_description) write_attr(tb.ds.get(), "descriptions", descriptions, part);
  }

  // begin() that leaves nothing half-made behind on failure: the caller sees the exception,
  // not a stray .part file, and the recorder ignores the rest of the run.
  void start(const RunDescription& run) {
    try {
      begin(run);
    } catch (...) {
      state = State::broken;
      meta.reset();
      for (Table* tb : {&time, &distance, &states, &outputs, &inputs, &ev_time, &ev_name, &ev_dir})
        tb->ds.reset();
      file.reset();
      std::error_code ec;
      fs::remove(part, ec);
      throw;
    }
  }

  void begin(const RunDescription& run) {
    silence_hdf5();
    for (const auto& [key, value] : run.attributes) {
      (void)value;
      if (reserved_meta_names().count(key))
        throw Error("run attribute '" + key + "' clashes with a /meta entry the HDF5 recorder " +
                    "writes itself; rename it");
      if (key.empty() || key.find('/') != std::string::npos || key == ".")
        throw Error("run attribute name '" + key + "' is not usable in HDF5 (empty or with '/')");
    }

    PlistId fapl(H5Pcreate(H5P_FILE_ACCESS));
    // STRONG: closing the file closes anything still open in it, so an error path that skips a
    // handle cannot keep the file open. Format bounds 1.8: readable by any HDF5 since 2008,
    // and stores many or large attributes densely instead of failing at 64 KiB.
    if (!fapl || H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) < 0 ||
        H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18) < 0)
      fail(part, "setting file access properties");
    file = FileId(H5Fcreate(part.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()));
    if (!file) fail(part, "creating the file");

    const hid_t f = file.get();
    const auto nx = static_cast<hsize_t>(run.states.size());
    const auto ny = static_cast<hsize_t>(run.outputs.size());
    const auto nu = static_cast<hsize_t>(run.inputs.size());
    time = make_table(f, "time", 1, 1, H5T_IEEE_F64LE);
    write_attr(time.ds.get(), "unit", std::string("s"), part);
    speed = run.speed;
    start_distance = run.start_distance;
    distance = make_table(f, "distance", 1, 1, H5T_IEEE_F64LE);
    write_attr(distance.ds.get(), "unit", std::string("m"), part);
    write_attr(distance.ds.get(), "description",
               std::string("track position of the reference point: start_distance + speed × time"),
               part);
    states = make_table(f, "states", 2, nx, H5T_IEEE_F64LE);
    describe_columns(states, run.states);
    outputs = make_table(f, "outputs", 2, ny, H5T_IEEE_F64LE);
    describe_columns(outputs, run.outputs);
    inputs = make_table(f, "inputs", 2, nu, H5T_IEEE_F64LE);
    describe_columns(inputs, run.inputs);

    GroupId events(H5Gcreate2(f, "events", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!events) fail(part, "creating group '/events'");
    ev_time = make_table(events.get(), "time", 1, 1, H5T_IEEE_F64LE);
    write_attr(ev_time.ds.get(), "unit", std::string("s"), part);
    {
      TypeId st = vlen_string_type(part);
      ev_name = make_table(events.get(), "name", 1, 1, st.get());
    }
    ev_dir = make_table(events.get(), "direction", 1, 1, H5T_STD_I32LE);
    write_attr(ev_dir.ds.get(), "description",
               std::string("+1 rising, -1 falling zero crossing of the event function"), part);

    meta = GroupId(H5Gcreate2(f, "meta", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!meta) fail(part, "creating group '/meta'");
    const hid_t m = meta.get();
    write_attr(m, "vdsim_version", run.version.empty() ? std::string(version) : run.version, part);
    write_attr(m, "model_type", run.model_type, part);
    write_attr(m, "speed", run.speed, part);
    write_attr(m, "speed_unit", std::string("m/s"), part);
    write_attr(m, "start_distance", run.start_distance, part);
    write_attr(m, "start_distance_unit", std::string("m"), part);
    write_attr(m, "config_file", run.config_file, part);
    write_attr(m, "integrator", run.integrator, part);
    write_attr(m, "created", utc_now(), part);
    // Until finish() overwrites it: a file a killed process left behind says it never ended.
    write_attr(m, "status", std::string("running"), part);
    write_attr(m, "stop_reason", std::string(), part);
    for (const auto& [key, value] : run.attributes) write_attr(m, key.c_str(), value, part);
    write_string_dataset(m, "config_text", run.config_text, part);

    t_buf.reserve(block_rows);
    s_buf.reserve(block_rows);
    x_buf.reserve(block_rows * nx);
    y_buf.reserve(block_rows * ny);
    u_buf.reserve(block_rows * nu);
    if (H5Fflush(f, H5F_SCOPE_LOCAL) < 0) fail(part, "flushing the file");
    state = State::begun;
  }

  // --- appending -------------------------------------------------------------------------

  void append(Table& tb, hid_t mem_type, const void* data, hsize_t offset, hsize_t rows,
              const char* what) {
    const hsize_t new_dims[2] = {offset + rows, tb.cols};
    if (H5Dset_extent(tb.ds.get(), new_dims) < 0) fail(part, std::string("extending ") + what);
    if (rows == 0 || tb.cols == 0) return;
    // The dataspace must be fetched after the extent changed: a space taken before still has
    // the old size and the selection below would fall outside it.
    SpaceId file_space(H5Dget_space(tb.ds.get()));
    const hsize_t start[2] = {offset, 0};
    const hsize_t count[2] = {rows, tb.cols};
    SpaceId mem_space(H5Screate_simple(tb.rank, count, nullptr));
    if (!file_space || !mem_space ||
        H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dwrite(tb.ds.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data) < 0)
      fail(part, std::string("writing ") + what);
  }

  // Back to what was fully written before a failed block, so the tables stay the same length.
  void roll_back() noexcept {
    for (Table* tb : {&time, &distance, &states, &outputs, &inputs}) {
      if (!tb->ds) continue;
      const hsize_t d[2] = {rows_written, tb->cols};
      H5Dset_extent(tb->ds.get(), d);
    }
    for (Table* tb : {&ev_time, &ev_name, &ev_dir}) {
      if (!tb->ds) continue;
      const hsize_t d[1] = {events_written};
      H5Dset_extent(tb->ds.get(), d);
    }
    H5Eclear2(H5E_DEFAULT);
  }

  void clear_buffers() {
    t_buf.clear();
    s_buf.clear();
    x_buf.clear();
    y_buf.clear();
    u_buf.clear();
    rows_buffered = 0;
    e_t.clear();
    e_name.clear();
    e_dir.clear();
  }

  void write_events() {
    const auto n = static_cast<hsize_t>(e_t.size());
    if (n == 0) return;
    std::vector<const char*> names;
    names.reserve(e_name.size());
    for (const auto& s : e_name) names.push_back(s.c_str());
    TypeId st = vlen_string_type(part);
    append(ev_time, H5T_NATIVE_DOUBLE, e_t.data(), events_written, n, "/events/time");
    append(ev_name, st.get(), names.data(), events_written, n, "/events/name");
    append(ev_dir, H5T_NATIVE_INT, e_dir.data(), events_written, n, "/events/direction");
    events_written += n;
    e_t.clear();
    e_name.clear();
    e_dir.clear();
  }

  // Writes the buffered block and any pending events, then flushes, so that what is on disk is
  // a consistent file up to this sample. On failure the block is dropped (memory stays
  // bounded), the tables are cut back to their last good length and later samples refuse.
  void write_block() {
    try {
      const auto n = static_cast<hsize_t>(rows_buffered);
      if (n > 0) {
        append(time, H5T_NATIVE_DOUBLE, t_buf.data(), rows_written, n, "/time");
        append(distance, H5T_NATIVE_DOUBLE, s_buf.data(), rows_written, n, "/distance");
        append(states, H5T_NATIVE_DOUBLE, x_buf.data(), rows_written, n, "/states");
        append(outputs, H5T_NATIVE_DOUBLE, y_buf.data(), rows_written, n, "/outputs");
        append(inputs, H5T_NATIVE_DOUBLE, u_buf.data(), rows_written, n, "/inputs");
        rows_written += n;
      }
      write_events();
      clear_buffers();
      if (H5Fflush(file.get(), H5F_SCOPE_LOCAL) < 0) fail(part, "flushing the file");
    } catch (const Error& e) {
      // rows_written only moves after all four tables took the block.
      roll_back();
      clear_buffers();
      io_error = e.what();
      throw;
    }
  }

  // --- finishing -------------------------------------------------------------------------

  struct Ending {
    std::string status;
    RunSummary summary;
  };

  void write_summary(const Ending& end) {
    const hid_t m = meta.get();
    const RunSummary& s = end.summary;
    write_attr(m, "status", end.status, part);
    write_attr(m, "stop_reason", s.stop_reason, part);
    write_attr(m, "t_start", s.t_start, part);
    write_attr(m, "t_end", s.t_end, part);
    write_attr(m, "t_reached", s.t_reached, part);
    // What the file holds, which is what a reader can rely on (a failed block is not in it).
    write_attr(m, "samples", static_cast<std::int64_t>(rows_written), part);
    write_attr(m, "events", static_cast<std::int64_t>(events_written), part);
    write_attr(m, "wall_time", s.wall_time, part);
    for (const char* name : {"t_start_unit", "t_end_unit", "t_reached_unit", "wall_time_unit"})
      write_attr(m, name, std::string("s"), part);
    // The summary may name the integrator when the description could not (e.g. a fallback).
    if (!s.integrator.empty()) write_attr(m, "integrator", s.integrator, part);

    GroupId solver;
    if (H5Lexists(m, "solver", H5P_DEFAULT) > 0)
      solver = GroupId(H5Gopen2(m, "solver", H5P_DEFAULT));
    else
      solver = GroupId(H5Gcreate2(m, "solver", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!solver) fail(part, "creating group '/meta/solver'");
    const hid_t g = solver.get();
    const SolverStatistics& st = s.statistics;
    write_attr(g, "steps", static_cast<std::int64_t>(st.steps), part);
    write_attr(g, "rhs_evaluations", static_cast<std::int64_t>(st.rhs_evaluations), part);
    write_attr(g, "jacobian_evaluations", static_cast<std::int64_t>(st.jacobian_evaluations), part);
    write_attr(g, "error_test_failures", static_cast<std::int64_t>(st.error_test_failures), part);
    write_attr(g, "nonlinear_iterations", static_cast<std::int64_t>(st.nonlinear_iterations), part);
    write_attr(g, "nonlinear_convergence_failures",
               static_cast<std::int64_t>(st.nonlinear_convergence_failures), part);
    write_attr(g, "restarts", static_cast<std::int64_t>(st.restarts), part);
    write_attr(g, "last_step", st.last_step, part);
    write_attr(g, "last_order", st.last_order, part);

    write_vector_dataset(m, "last_state", s.last_state, part);
  }

  // Every step is tried even when an earlier one failed (a file with the samples but no
  // summary is still worth having); the first failure is thrown at the end.
  void finish(const Ending& end) {
    if (state == State::finished) throw Error("Hdf5Recorder '" + path + "': finish() called twice");
    if (state == State::broken) return;  // begin() failed and removed the file
    if (state == State::constructed) start(RunDescription{});
    silence_hdf5();
    state = State::finished;

    std::string first_error;
    auto attempt = [&](auto&& step) {
      try {
        step();
      } catch (const std::exception& e) {
        if (first_error.empty()) first_error = e.what();
      }
    };
    if (io_error.empty()) attempt([&] { write_block(); });
    attempt([&] { write_summary(end); });
    attempt([&] {
      for (Table* tb : {&time, &distance, &states, &outputs, &inputs, &ev_time, &ev_name, &ev_dir})
        tb->ds.reset();
      meta.reset();
      if (file.close() < 0) fail(part, "closing the file");
    });
    if (options.before_rename) attempt([&] { options.before_rename(part); });
    attempt([&] {
      std::error_code ec;
      if (!options.overwrite && fs::exists(path, ec))
        throw Error("'" + path + "' appeared while the run was writing; the results are kept in '" +
                    part + "'");
      fs::rename(part, path, ec);
      if (ec)
        throw Error("cannot rename '" + part + "' to '" + path + "': " + ec.message() +
                    "; the results are kept in '" + part + "'");
    });
    if (!first_error.empty()) throw Error(first_error);
  }
};

// ---------------------------------------------------------------------------------------------

Hdf5Recorder::Hdf5Recorder(std::string path, Options options) : impl_(std::make_unique<Impl>()) {
  silence_hdf5();
  if (options.chunk_rows < 1) throw Error("Hdf5Recorder: chunk_rows must be at least 1");
  if (options.deflate < 0 || options.deflate > 9)
    throw Error("Hdf5Recorder: deflate level must be 0..9, not " + std::to_string(options.deflate));
  if (options.flush_every < 1) throw Error("Hdf5Recorder: flush_every must be at least 1");
  if (path.empty()) throw Error("Hdf5Recorder: the output file name is empty");

  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) throw Error("output file '" + path + "' is a directory");
  if (fs::exists(p, ec) && !options.overwrite)
    throw Error("output file '" + path +
                "' already exists; pass --force to overwrite it, or choose another name");
  const fs::path dir = p.parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw Error("cannot write '" + path + "': directory '" + dir.string() + "' does not exist");

  impl_->path = std::move(path);
  impl_->part = impl_->path + ".part";
  impl_->options = options;
  impl_->block_rows =
      std::min<std::size_t>(options.chunk_rows, static_cast<std::size_t>(options.flush_every));
}

Hdf5Recorder::~Hdf5Recorder() {
  if (!impl_ || impl_->state != Impl::State::begun) return;
  if (impl_->rows_written == 0 && impl_->rows_buffered == 0) {
    // Nothing was recorded (the set-up failed after begin(), e.g. another recorder refused its
    // channels): an existing <path> stays as it was, and no stub is left behind.
    impl_->state = Impl::State::broken;
    for (Table* tb : {&impl_->time, &impl_->distance, &impl_->states, &impl_->outputs,
                      &impl_->inputs, &impl_->ev_time, &impl_->ev_name, &impl_->ev_dir})
      tb->ds.reset();
    impl_->meta.reset();
    impl_->file.reset();
    std::error_code ec;
    fs::remove(impl_->part, ec);
    return;
  }
  try {
    Impl::Ending end;
    end.status = "incomplete";
    end.summary.stop_reason =
        "the recorder was destroyed before finish() was called (the run ended by an exception "
        "or an early return)";
    end.summary.t_start = impl_->first_t;
    end.summary.t_end = std::numeric_limits<double>::quiet_NaN();  // not known here
    end.summary.t_reached = impl_->last_t;
    end.summary.wall_time = std::numeric_limits<double>::quiet_NaN();
    end.summary.last_state = impl_->last_x;
    impl_->finish(end);
  } catch (...) {
    // A destructor may run during unwinding; there is nobody to report to.
  }
}

void Hdf5Recorder::begin(const RunDescription& run) {
  Impl& d = *impl_;
  if (d.state != Impl::State::constructed)
    throw Error("Hdf5Recorder '" + d.path + "': begin() called twice");
  d.start(run);
}

void Hdf5Recorder::sample(double t, ConstVecRef x, ConstVecRef y, ConstVecRef u) {
  Impl& d = *impl_;
  if (d.state != Impl::State::begun)
    throw Error("Hdf5Recorder '" + d.path + "': sample() outside begin()/finish()");
  if (!d.io_error.empty()) throw Error(d.io_error);
  auto check = [&](const char* what, Eigen::Index got, hsize_t want) {
    if (static_cast<hsize_t>(got) != want)
      throw Error("Hdf5Recorder '" + d.path + "': sample at t = " + std::to_string(t) + " has " +
                  std::to_string(got) + " " + what + ", the run declared " + std::to_string(want));
  };
  check("states", x.size(), d.states.cols);
  check("outputs", y.size(), d.outputs.cols);
  check("inputs", u.size(), d.inputs.cols);

  d.t_buf.push_back(t);
  d.s_buf.push_back(d.start_distance + d.speed * t);
  d.x_buf.insert(d.x_buf.end(), x.data(), x.data() + x.size());
  d.y_buf.insert(d.y_buf.end(), y.data(), y.data() + y.size());
  d.u_buf.insert(d.u_buf.end(), u.data(), u.data() + u.size());
  ++d.rows_buffered;
  d.max_rows_buffered = std::max(d.max_rows_buffered, d.rows_buffered);
  if (std::isnan(d.first_t)) d.first_t = t;
  d.last_t = t;
  d.last_x = x;
  if (d.rows_buffered >= d.block_rows) d.write_block();
}

void Hdf5Recorder::event(double t, const std::string& name, int direction) {
  Impl& d = *impl_;
  if (d.state != Impl::State::begun)
    throw Error("Hdf5Recorder '" + d.path + "': event() outside begin()/finish()");
  if (!d.io_error.empty()) throw Error(d.io_error);
  d.e_t.push_back(t);
  d.e_name.push_back(name);
  d.e_dir.push_back(direction);
  // Events are usually rare, but a chattering contact must not grow memory either.
  if (d.e_t.size() >= d.block_rows) {
    try {
      d.write_events();
    } catch (const Error& e) {
      d.roll_back();
      d.e_t.clear();
      d.e_name.clear();
      d.e_dir.clear();
      d.io_error = e.what();
      throw;
    }
  }
}

void Hdf5Recorder::finish(const RunSummary& summary) {
  Impl::Ending end;
  end.status = to_string(summary.status);
  end.summary = summary;
  impl_->finish(end);
}

const std::string& Hdf5Recorder::path() const {
  return impl_->path;
}
std::string Hdf5Recorder::part_path() const {
  return impl_->part;
}
std::size_t Hdf5Recorder::buffered_rows() const {
  return impl_->rows_buffered;
}
std::size_t Hdf5Recorder::max_buffered_rows() const {
  return impl_->max_rows_buffered;
}
long Hdf5Recorder::samples_written() const {
  return static_cast<long>(impl_->rows_written);
}

}  // namespace vdsim
