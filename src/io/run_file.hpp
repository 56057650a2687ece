// Reader for the run files Hdf5Recorder writes (layout: tools/README.md, "Run files").
//
// The whole file is read into memory: this is for tests, post-processing and regression checks,
// not for streaming very long runs. HDF5 types stay out of this header.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

namespace vdsim {

struct RunFile {
  struct Event {
    double t = 0.0;  // s
    std::string name;
    int direction = 0;  // +1 rising, -1 falling
  };

  std::string path;  // as given to read_run_file

  Eigen::VectorXd time;      // s, one entry per sample
  Eigen::VectorXd distance;  // m, track position per sample (empty in files before /distance)
  Eigen::MatrixXd states;    // samples x states
  Eigen::MatrixXd outputs;   // samples x outputs
  Eigen::MatrixXd inputs;    // samples x inputs
  std::vector<std::string> state_names, state_units;
  std::vector<std::string> output_names, output_units;
  std::vector<std::string> input_names, input_units;

  // /meta attributes by kind: text (status, stop_reason, model_type, ... and the run's own
  // attributes) and numbers (speed, t_start, t_end, t_reached, samples, events, wall_time).
  std::map<std::string, std::string> meta_text;
  std::map<std::string, double> meta_number;
  std::map<std::string, double> solver;  // /meta/solver: steps, rhs_evaluations, ...
  std::vector<Event> events;
  std::string config_text;
  Eigen::VectorXd last_state;

  long samples() const { return static_cast<long>(time.size()); }

  // The time series of a state, output or input (searched in that order). Throws vdsim::Error
  // naming the closest match and listing the channels when `name` is not there.
  Eigen::VectorXd column(const std::string& name) const;
  std::string unit(const std::string& name) const;
  bool has_column(const std::string& name) const;
  // States, then outputs, then inputs.
  std::vector<std::string> channel_names() const;

  // /meta entries, throwing vdsim::Error naming the file and key when absent.
  const std::string& text(const std::string& key) const;
  double number(const std::string& key) const;
};

// Throws vdsim::Error for a missing file, a file that is not HDF5, or a missing or inconsistent
// dataset, naming the file and the dataset.
RunFile read_run_file(const std::string& path);

}  // namespace vdsim
