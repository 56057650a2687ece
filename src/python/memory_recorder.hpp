// The Python module's recorder: keeps every sample in memory so run() can hand the run back as
// NumPy arrays. This is the one recorder that breaks sim/recorder.hpp's "must not hold all
// samples" rule, on purpose: a Python caller asked for the arrays. Memory is
// 8 bytes × samples × (1 + states + outputs + inputs); run(..., output="x.h5") also streams the
// run to a file through the HDF5 recorder as the CLI does.
#pragma once

#include <string>
#include <vector>

#include "sim/recorder.hpp"

namespace vdsim::python {

class MemoryRecorder final : public Recorder {
 public:
  void begin(const RunDescription& run) override;
  void sample(double t, ConstVecRef x, ConstVecRef y, ConstVecRef u) override;
  void event(double t, const std::string& name, int direction) override;
  void finish(const RunSummary& summary) override;

  RunDescription run;
  RunSummary summary;
  bool finished = false;
  std::vector<double> time;                     // s, one per sample
  std::vector<double> states, outputs, inputs;  // row-major: sample × channel
  std::vector<double> event_time;               // s
  std::vector<std::string> event_name;
  std::vector<int> event_direction;  // +1 rising, −1 falling
};

}  // namespace vdsim::python
