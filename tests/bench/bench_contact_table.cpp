// Benchmark (run on demand, not a test): the S1002/UIC60 contact table of the Manchester pair,
// 2001 shifts (±10 mm, 0.01 mm) with two-point detection, on one core.
//   build/release/tests/bench_contact_table [repeats]
// Prints the fastest of the repeats (wall and CPU time of the sweep alone, and with the file
// reading and profile fitting).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "io/wheel_rail_profile_files.hpp"
#include "models/contact/wheel_rail_pair.hpp"

using namespace vdsim;

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::stoi(argv[1]) : 3;
  const std::string dir = std::string(VDSIM_SHARED_DIR) + "/refdata/profiles/";
  contact::PairSettings s;  // the README's case
  s.flange_back_at = -0.070;
  s.axle_load = 1e5;
  std::vector<double> y;
  for (int i = -1000; i <= 1000; ++i) y.push_back(i * 1e-5);
  double best_wall = 1e9, best_cpu = 1e9, best_total = 1e9;
  std::size_t two_point = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto w = io::read_wheel_rail_profile(dir + "mbench_S1002_v3.prw", io::ProfileRole::wheel);
    const auto rl = io::read_wheel_rail_profile(dir + "mbench_UIC60_v3.prr", io::ProfileRole::rail);
    const contact::WheelRailPair pair(w, rl, s);
    const auto t1 = std::chrono::steady_clock::now();
    const std::clock_t c1 = std::clock();
    const auto sw = pair.sweep(y);
    const std::clock_t c2 = std::clock();
    const auto t2 = std::chrono::steady_clock::now();
    two_point = 0;
    for (const auto& x : sw) two_point += x.left.two_point() || x.right.two_point();
    best_wall = std::min(best_wall, std::chrono::duration<double>(t2 - t1).count());
    best_total = std::min(best_total, std::chrono::duration<double>(t2 - t0).count());
    best_cpu = std::min(best_cpu, double(c2 - c1) / CLOCKS_PER_SEC);
  }
  std::printf("contact table S1002/UIC60, %zu shifts (%zu in two-point contact), fastest of %d:\n",
              y.size(), two_point, repeats);
  std::printf("  sweep: %.3f s wall, %.3f s CPU; with reading and fitting: %.3f s wall\n",
              best_wall, best_cpu, best_total);
}
