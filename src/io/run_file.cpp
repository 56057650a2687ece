#include "io/run_file.hpp"

#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <utility>

#include "core/errors.hpp"
#include "core/layout.hpp"
#include "io/hdf5_util.hpp"

namespace vdsim {

using namespace h5detail;

namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error("run file '" + path_ + "': " + what);
  }
  [[noreturn]] void fail_hdf5(const std::string& what) const {
    fail("HDF5 error while " + what + ": " + hdf5_error_text());
  }

  void open() {
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec)) fail("no such file");
    if (std::filesystem::is_directory(path_, ec)) fail("is a directory, not a run file");
    const htri_t is_h5 = H5Fis_hdf5(path_.c_str());
    if (is_h5 == 0)
      fail("not an HDF5 file (a vdsim run file is written by the HDF5 recorder, e.g. run.h5)");
    if (is_h5 < 0) fail_hdf5("checking the file type");
    file_ = std::make_unique<FileId>(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!*file_) fail_hdf5("opening the file");
  }

  hid_t file() const { return file_->get(); }

  // True when every component of `path` (relative to the file root) exists.
  bool exists(const std::string& path) const {
    std::string partial;
    std::istringstream is(path);
    for (std::string part; std::getline(is, part, '/');) {
      if (part.empty()) continue;
      partial += (partial.empty() ? "" : "/") + part;
      if (H5Lexists(file(), partial.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    return true;
  }

  DatasetId open_dataset(const std::string& name) const {
    if (!exists(name)) fail("no dataset '/" + name + "' (is this a vdsim run file?)");
    DatasetId ds(H5Dopen2(file(), name.c_str(), H5P_DEFAULT));
    if (!ds) fail_hdf5("opening dataset '/" + name + "'");
    return ds;
  }

  // Dimensions of a dataset, checking its rank.
  std::vector<hsize_t> dims(hid_t ds, int rank, const std::string& name) const {
    SpaceId space(H5Dget_space(ds));
    const int r = space ? H5Sget_simple_extent_ndims(space.get()) : -1;
    if (r < 0) fail_hdf5("reading the shape of '/" + name + "'");
    if (r != rank)
      fail("dataset '/" + name + "' has rank " + std::to_string(r) + ", expected " +
           std::to_string(rank));
    std::vector<hsize_t> d(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
    return d;
  }

  Eigen::VectorXd read_vector(const std::string& name) const {
    DatasetId ds = open_dataset(name);
    const auto d = dims(ds.get(), 1, name);
    Eigen::VectorXd v(static_cast<Eigen::Index>(d[0]));
    if (d[0] > 0 &&
        H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail_hdf5("reading '/" + name + "'");
    return v;
  }

  std::vector<int> read_ints(const std::string& name) const {
    DatasetId ds = open_dataset(name);
    const auto d = dims(ds.get(), 1, name);
    std::vector<int> v(d[0]);
    if (d[0] > 0 && H5Dread(ds.get(), H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail_hdf5("reading '/" + name + "'");
    return v;
  }

  // HDF5 stores rows contiguously (row-major); read into a row-major matrix, then let Eigen
  // reorder into its default column-major storage.
  Eigen::MatrixXd read_matrix(const std::string& name) const {
    DatasetId ds = open_dataset(name);
    const auto d = dims(ds.get(), 2, name);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(
        static_cast<Eigen::Index>(d[0]), static_cast<Eigen::Index>(d[1]));
    if (m.size() > 0 &&
        H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.data()) < 0)
      fail_hdf5("reading '/" + name + "'");
    return m;
  }

  // Strings of an attribute or dataset, variable-length (what vdsim writes) or fixed-length
  // (what some other tools write). `read` is H5Aread or H5Dread bound to the object.
  template <class ReadFn>
  std::vector<std::string> read_strings(hid_t ftype, hid_t space, ReadFn read,
                                        const std::string& what) const {
    if (H5Tget_class(ftype) != H5T_STRING) fail(what + " is not text");
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (n < 0) fail_hdf5("reading the size of " + what);
    std::vector<std::string> out;
    if (n == 0) return out;
    TypeId mtype(H5Tcopy(H5T_C_S1));
    if (H5Tis_variable_str(ftype) > 0) {
      H5Tset_size(mtype.get(), H5T_VARIABLE);
      H5Tset_cset(mtype.get(), H5Tget_cset(ftype));
      std::vector<char*> buf(static_cast<std::size_t>(n), nullptr);
      if (read(mtype.get(), buf.data()) < 0) fail_hdf5("reading " + what);
      for (char* s : buf) out.emplace_back(s ? s : "");
      H5Dvlen_reclaim(mtype.get(), space, H5P_DEFAULT, buf.data());
    } else {
      const std::size_t size = H5Tget_size(ftype);
      H5Tset_size(mtype.get(), size);
      H5Tset_cset(mtype.get(), H5Tget_cset(ftype));
      std::vector<char> buf(size * static_cast<std::size_t>(n));
      if (read(mtype.get(), buf.data()) < 0) fail_hdf5("reading " + what);
      for (hssize_t i = 0; i < n; ++i) {
        const char* s = buf.data() + static_cast<std::size_t>(i) * size;
        out.emplace_back(s, strnlen(s, size));
      }
    }
    return out;
  }

  std::vector<std::string> read_string_attr(hid_t obj, const char* name,
                                            const std::string& owner) const {
    const std::string what = "attribute '" + std::string(name) + "' of '" + owner + "'";
    const htri_t e = H5Aexists(obj, name);
    if (e <= 0) {
      H5Eclear2(H5E_DEFAULT);
      fail("no " + what);
    }
    AttrId attr(H5Aopen(obj, name, H5P_DEFAULT));
    TypeId ftype(H5Aget_type(attr.get()));
    SpaceId space(H5Aget_space(attr.get()));
    if (!attr || !ftype || !space) fail_hdf5("opening " + what);
    const hid_t a = attr.get();
    return read_strings(
        ftype.get(), space.get(), [a](hid_t mt, void* buf) { return H5Aread(a, mt, buf); }, what);
  }

  std::vector<std::string> read_string_dataset(const std::string& name) const {
    DatasetId ds = open_dataset(name);
    TypeId ftype(H5Dget_type(ds.get()));
    SpaceId space(H5Dget_space(ds.get()));
    if (!ftype || !space) fail_hdf5("opening '/" + name + "'");
    const hid_t d = ds.get();
    return read_strings(
        ftype.get(), space.get(),
        [d](hid_t mt, void* buf) { return H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
        "dataset '/" + name + "'");
  }

  // A channel table with its "names" and "units", checked against each other and the time.
  void read_table(const std::string& name, Eigen::Index rows, Eigen::MatrixXd& values,
                  std::vector<std::string>& names, std::vector<std::string>& units) const {
    values = read_matrix(name);
    DatasetId ds = open_dataset(name);
    names = read_string_attr(ds.get(), "names", "/" + name);
    units = read_string_attr(ds.get(), "units", "/" + name);
    if (values.rows() != rows)
      fail("'/" + name + "' has " + std::to_string(values.rows()) + " rows but '/time' has " +
           std::to_string(rows) + " (the file is damaged)");
    if (names.size() != static_cast<std::size_t>(values.cols()) || units.size() != names.size())
      fail("'/" + name + "' has " + std::to_string(values.cols()) + " columns but " +
           std::to_string(names.size()) + " names and " + std::to_string(units.size()) + " units");
  }

  // Scalar /meta attributes, sorted by type; array attributes are not part of the format.
  struct AttrSink {
    const Reader* reader;
    std::map<std::string, std::string>* text;
    std::map<std::string, double>* number;
    std::string owner;
    std::string error;
  };

  static herr_t visit_attr(hid_t obj, const char* name, const H5A_info_t*, void* data) {
    auto* sink = static_cast<AttrSink*>(data);
    try {
      AttrId attr(H5Aopen(obj, name, H5P_DEFAULT));
      TypeId ftype(H5Aget_type(attr.get()));
      SpaceId space(H5Aget_space(attr.get()));
      if (!attr || !ftype || !space)
        sink->reader->fail_hdf5("opening attribute '" + std::string(name) + "'");
      if (H5Sget_simple_extent_npoints(space.get()) != 1) return 0;
      const H5T_class_t cls = H5Tget_class(ftype.get());
      if (cls == H5T_STRING && sink->text) {
        const hid_t a = attr.get();
        auto v = sink->reader->read_strings(
            ftype.get(), space.get(), [a](hid_t mt, void* buf) { return H5Aread(a, mt, buf); },
            "attribute '" + std::string(name) + "' of '" + sink->owner + "'");
        (*sink->text)[name] = v.empty() ? std::string() : v.front();
      } else if ((cls == H5T_INTEGER || cls == H5T_FLOAT) && sink->number) {
        double v = 0.0;
        if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0)
          sink->reader->fail_hdf5("reading attribute '" + std::string(name) + "'");
        (*sink->number)[name] = v;
      }
      return 0;
    } catch (const std::exception& e) {
      // Exceptions must not cross HDF5's C frames; carry the message out instead.
      sink->error = e.what();
      return -1;
    }
  }

  void read_attrs(const std::string& group, std::map<std::string, std::string>* text,
                  std::map<std::string, double>* number) const {
    if (!exists(group)) fail("no group '/" + group + "' (is this a vdsim run file?)");
    GroupId g(H5Gopen2(file(), group.c_str(), H5P_DEFAULT));
    if (!g) fail_hdf5("opening group '/" + group + "'");
    AttrSink sink{this, text, number, "/" + group, {}};
    hsize_t idx = 0;
    if (H5Aiterate2(g.get(), H5_INDEX_NAME, H5_ITER_NATIVE, &idx, visit_attr, &sink) < 0) {
      if (!sink.error.empty()) throw Error(sink.error);
      fail_hdf5("reading the attributes of '/" + group + "'");
    }
  }

 private:
  std::string path_;
  std::unique_ptr<FileId> file_;
};

}  // namespace

RunFile read_run_file(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // library code does not print
  Reader r(path);
  r.open();

  RunFile rf;
  rf.path = path;
  rf.time = r.read_vector("time");
  const Eigen::Index n = rf.time.size();
  if (r.exists("distance")) {
    rf.distance = r.read_vector("distance");
    if (rf.distance.size() != n)
      r.fail("'/distance' and '/time' differ in length (the file is damaged)");
  }
  r.read_table("states", n, rf.states, rf.state_names, rf.state_units);
  r.read_table("outputs", n, rf.outputs, rf.output_names, rf.output_units);
  r.read_table("inputs", n, rf.inputs, rf.input_names, rf.input_units);

  const Eigen::VectorXd et = r.read_vector("events/time");
  const std::vector<std::string> en = r.read_string_dataset("events/name");
  const std::vector<int> ed = r.read_ints("events/direction");
  if (en.size() != static_cast<std::size_t>(et.size()) || ed.size() != en.size())
    r.fail("the datasets in '/events' differ in length (the file is damaged)");
  for (std::size_t i = 0; i < en.size(); ++i)
    rf.events.push_back({et[static_cast<Eigen::Index>(i)], en[i], ed[i]});

  r.read_attrs("meta", &rf.meta_text, &rf.meta_number);
  // A file whose run was killed before finish() has no solver group yet.
  if (r.exists("meta/solver")) r.read_attrs("meta/solver", nullptr, &rf.solver);
  if (r.exists("meta/last_state")) rf.last_state = r.read_vector("meta/last_state");
  const auto cfg = r.read_string_dataset("meta/config_text");
  rf.config_text = cfg.empty() ? std::string() : cfg.front();
  return rf;
}

namespace {

struct Found {
  const Eigen::MatrixXd* table = nullptr;
  const std::vector<std::string>* units = nullptr;
  Eigen::Index col = -1;
};

Found find_channel(const RunFile& rf, const std::string& name) {
  struct Group {
    const Eigen::MatrixXd* table;
    const std::vector<std::string>* names;
    const std::vector<std::string>* units;
  };
  const Group groups[] = {{&rf.states, &rf.state_names, &rf.state_units},
                          {&rf.outputs, &rf.output_names, &rf.output_units},
                          {&rf.inputs, &rf.input_names, &rf.input_units}};
  for (const Group& g : groups)
    for (std::size_t i = 0; i < g.names->size(); ++i)
      if ((*g.names)[i] == name) return {g.table, g.units, static_cast<Eigen::Index>(i)};
  return {};
}

[[noreturn]] void unknown_channel(const RunFile& rf, const std::string& name) {
  const auto all = rf.channel_names();
  std::ostringstream os;
  os << "run file '" << rf.path << "' has no channel '" << name << "'";
  const std::string near = closest_match(name, all);
  if (!near.empty()) os << " (did you mean '" << near << "'?)";
  os << "; its channels are:";
  for (const auto& c : all) os << ' ' << c;
  if (all.empty()) os << " (none)";
  throw Error(os.str());
}

}  // namespace

Eigen::VectorXd RunFile::column(const std::string& name) const {
  const Found f = find_channel(*this, name);
  if (!f.table) unknown_channel(*this, name);
  return f.table->col(f.col);
}

std::string RunFile::unit(const std::string& name) const {
  if (name == "time") return "s";
  const Found f = find_channel(*this, name);
  if (!f.table) unknown_channel(*this, name);
  return (*f.units)[static_cast<std::size_t>(f.col)];
}

bool RunFile::has_column(const std::string& name) const {
  return find_channel(*this, name).table != nullptr;
}

std::vector<std::string> RunFile::channel_names() const {
  std::vector<std::string> all = state_names;
  all.insert(all.end(), output_names.begin(), output_names.end());
  all.insert(all.end(), input_names.begin(), input_names.end());
  return all;
}

const std::string& RunFile::text(const std::string& key) const {
  const auto it = meta_text.find(key);
  if (it == meta_text.end())
    throw Error("run file '" + path + "' has no text entry '" + key + "' in /meta");
  return it->second;
}

double RunFile::number(const std::string& key) const {
  const auto it = meta_number.find(key);
  if (it == meta_number.end())
    throw Error("run file '" + path + "' has no number '" + key + "' in /meta");
  return it->second;
}

}  // namespace vdsim
