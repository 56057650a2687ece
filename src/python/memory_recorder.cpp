#include "python/memory_recorder.hpp"

namespace vdsim::python {

namespace {
void append(std::vector<double>& to, ConstVecRef v) {
  to.insert(to.end(), v.data(), v.data() + v.size());
}
}  // namespace

void MemoryRecorder::begin(const RunDescription& r) {
  run = r;
}

void MemoryRecorder::sample(double t, ConstVecRef x, ConstVecRef y, ConstVecRef u) {
  time.push_back(t);
  append(states, x);
  append(outputs, y);
  append(inputs, u);
}

void MemoryRecorder::event(double t, const std::string& name, int direction) {
  event_time.push_back(t);
  event_name.push_back(name);
  event_direction.push_back(direction);
}

void MemoryRecorder::finish(const RunSummary& s) {
  summary = s;
  finished = true;
}

}  // namespace vdsim::python
