// Recorder that writes a run to an HDF5 file (layout: tools/README.md, "Run files").
//
// The file is written as "<path>.part" and renamed to <path> when the recorder is done: in
// finish() whatever the status, or in the destructor if finish() was never called. So <path>
// always holds a valid file whose /meta says why the run stopped, and a ".part" file left behind
// means the process was killed (its /meta/status is still "running").
//
// Samples are buffered in row blocks and written one block at a time (then H5Fflush), so memory
// stays flat however long the run and a killed process loses at most one block.
//
// HDF5 types stay out of this header: users of the recorder need neither the HDF5 include
// directory nor its library on their link line.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "sim/recorder.hpp"

namespace vdsim {

struct Hdf5RecorderOptions {
  bool overwrite = false;         // replace an existing <path> (the CLI's --force)
  std::size_t chunk_rows = 1024;  // rows per HDF5 chunk and per in-memory block (>= 1)
  int deflate = 4;                // 0..9; 0 writes uncompressed and without the shuffle filter
  // Samples between flushes to disk: a block is written early when fewer than chunk_rows rows
  // have come in since the last flush. Smaller values lose less on a crash but cost partial
  // chunk rewrites.
  long flush_every = 1024;
  // Called in finish() after the file is complete and closed, before it is renamed, with the
  // ".part" path: more groups can be added (vdsim run's /ride_indices) under the same
  // protection as the samples. A throw is reported by finish() after the rename.
  std::function<void(const std::string& part_path)> before_rename = nullptr;
};

class Hdf5Recorder final : public Recorder {
 public:
  using Options = Hdf5RecorderOptions;

  // Throws vdsim::Error if <path> exists and !options.overwrite, if the directory does not
  // exist, or if the options are out of range. The file itself is created in begin().
  explicit Hdf5Recorder(std::string path, Options options = {});
  // Without finish(): writes what is buffered, sets /meta/status "incomplete" and renames; when
  // no sample was recorded (the run failed while being set up) the ".part" file is removed
  // instead, so an existing <path> is never replaced by an empty file. Never throws.
  ~Hdf5Recorder() override;

  Hdf5Recorder(const Hdf5Recorder&) = delete;
  Hdf5Recorder& operator=(const Hdf5Recorder&) = delete;

  void begin(const RunDescription& run) override;
  void sample(double t, ConstVecRef x, ConstVecRef y, ConstVecRef u) override;
  void event(double t, const std::string& name, int direction) override;
  // Writes the rest, the summary and the solver statistics, closes and renames. Every step is
  // attempted even if an earlier one fails; the first failure is then thrown. Called without
  // begin() (a run that failed while being set up), it writes a file with no channels that
  // records the status and the reason.
  // Besides /time the file has /distance (m): the excitation's reference point,
  // RunDescription::start_distance + speed × t.
  void finish(const RunSummary& summary) override;

  const std::string& path() const;
  std::string part_path() const;  // path() + ".part"
  // Samples held in memory now, and the most held at any time in this run (<= chunk_rows).
  std::size_t buffered_rows() const;
  std::size_t max_buffered_rows() const;
  long samples_written() const;  // rows already in the file

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vdsim
