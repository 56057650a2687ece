// Sweeps: case generation (grid order, names, ranges), the thread scheduler (results by case
// index whatever the thread count, failures recorded, max_cases / interrupt / a failing `done`),
// the per-run summary metrics against closed forms, the sweep file's strict reading and its
// messages, and the case records (exact round trip).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "io/sweep_config.hpp"
#include "io/sweep_output.hpp"
#include "sim/simulation.hpp"
#include "studies/sweep.hpp"
#include "support/run_to_memory.hpp"

namespace vdsim {
namespace {

namespace fs = std::filesystem;
using namespace sweep;

std::string all_messages(const InputError& e) {
  std::string s;
  for (const auto& d : e.diagnostics()) s += d.str() + "\n";
  return s;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// ---------------------------------------------------------------------------------------------
// Case generation.

TEST(SweepCases, GridIsTheProductWithTheFirstAxisSlowest) {
  const auto cases =
      grid({{"speed", {"20 m/s", "25 m/s"}}, {"track.alignment.seed", {"1", "2", "3"}}});
  ASSERT_EQ(cases.size(), 6u);
  // Nested loops in axis order: speed outer, seed inner.
  const char* expected[6][2] = {{"20 m/s", "1"}, {"20 m/s", "2"}, {"20 m/s", "3"},
                                {"25 m/s", "1"}, {"25 m/s", "2"}, {"25 m/s", "3"}};
  std::set<std::string> names;
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(cases[k].index, k);
    ASSERT_EQ(cases[k].settings.size(), 2u);
    EXPECT_EQ(cases[k].settings[0].value, expected[k][0]);
    EXPECT_EQ(cases[k].settings[1].value, expected[k][1]);
    names.insert(cases[k].name);
  }
  EXPECT_EQ(names.size(), 6u);
  EXPECT_EQ(cases[4].name, "c004_speed-25_m_s_seed-2");
  EXPECT_EQ(cases[4].overrides(),
            (std::vector<std::string>{"speed=25 m/s", "track.alignment.seed=2"}));
  // The same axes give the same cases (names are part of a case's identity on disk).
  const auto again =
      grid({{"speed", {"20 m/s", "25 m/s"}}, {"track.alignment.seed", {"1", "2", "3"}}});
  for (int k = 0; k < 6; ++k) EXPECT_EQ(again[k].name, cases[k].name);
}

TEST(SweepCases, GridRejectsNoAxesAndEmptyAxes) {
  EXPECT_THROW(grid({}), Error);
  EXPECT_THROW(grid({{"speed", {}}}), Error);
}

TEST(SweepCases, IndexWidthGrowsWithTheCaseCount) {
  std::vector<std::string> v;
  for (int k = 0; k < 1200; ++k) v.push_back(std::to_string(k));
  const auto cases = grid({{"x", v}});
  EXPECT_EQ(cases[7].name, "c0007_x-7");
  EXPECT_EQ(cases[1199].name, "c1199_x-1199");
}

TEST(SweepCases, ListedCasesUseTheirLabel) {
  const auto cases = listed({{"soft", {{"model.parameters.k", "1e5 N/m"}}},
                             {"", {{"speed", "30 m/s"}, {"integrator.max_steps", "5"}}}});
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].name, "c000_soft");
  EXPECT_EQ(cases[1].name, "c001_speed-30_m_s_max_steps-5");
  EXPECT_EQ(cases[1].describe(), "speed=30 m/s, integrator.max_steps=5");
}

TEST(SweepCases, SafeName) {
  EXPECT_EQ(safe_name("{type: sinusoid, amplitude: 5 mm}"), "type_sinusoid_amplitude_5_mm");
  EXPECT_EQ(safe_name("141.4 lbf*s/ft"), "141.4_lbf_s_ft");
  EXPECT_EQ(safe_name("abcdef", 3), "abc");
}

TEST(SweepCases, LinspaceHitsBothEnds) {
  // Equally spaced integers are exact in binary: from + (to − from)·k/(n − 1) = 20 + 5k.
  const auto v = linspace(20.0, 45.0, 6);
  ASSERT_EQ(v.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(v[k], 20.0 + 5.0 * k);
  const auto w = linspace(0.1, 0.7, 7);
  EXPECT_EQ(w.front(), 0.1);
  EXPECT_EQ(w.back(), 0.7);  // exactly `to`, not 0.1 + 6·0.1
  EXPECT_EQ(linspace(3.0, 9.0, 1), std::vector<double>{3.0});
  EXPECT_THROW(linspace(0, 1, 0), Error);
}

TEST(SweepCases, FingerprintIsFnv1a64) {
  // Published FNV-1a 64-bit test vectors (Fowler/Noll/Vo reference test suite).
  EXPECT_EQ(fingerprint(""), "cbf29ce484222325");
  EXPECT_EQ(fingerprint("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fingerprint("foobar"), "85944171f73967e8");
}

TEST(SweepCases, ShareIsRoundRobinAndCoversEveryCase) {
  std::vector<std::string> v;
  for (int k = 0; k < 7; ++k) v.push_back(std::to_string(k));
  const auto cases = grid({{"x", v}});
  const auto r0 = share(cases, 0, 2), r1 = share(cases, 1, 2);
  ASSERT_EQ(r0.size(), 4u);
  ASSERT_EQ(r1.size(), 3u);
  for (std::size_t k = 0; k < r0.size(); ++k) EXPECT_EQ(r0[k].index, static_cast<int>(2 * k));
  for (std::size_t k = 0; k < r1.size(); ++k) EXPECT_EQ(r1[k].index, static_cast<int>(2 * k + 1));
  EXPECT_THROW(share(cases, 2, 2), Error);
}

// ---------------------------------------------------------------------------------------------
// Scheduler.

std::vector<Case> numbered(int n) {
  std::vector<std::string> v;
  for (int k = 0; k < n; ++k) v.push_back(std::to_string(k));
  return grid({{"x", v}});
}

// A case whose result is a function of its value only, taking a value-dependent time so that
// with several threads the cases finish out of order.
CaseResult slow_square(const Case& c, const CaseContext&) {
  const int x = std::stoi(c.settings[0].value);
  std::this_thread::sleep_for(std::chrono::milliseconds((x * 7) % 5));
  CaseResult r;
  r.metrics = {std::sqrt(static_cast<double>(x)), static_cast<double>(x * x)};
  return r;
}

TEST(SweepScheduler, ResultsAreByCaseIndexWhateverTheThreadCount) {
  const auto cases = numbered(23);
  std::vector<ScheduleReport> reports;
  for (int threads : {1, 2, 5}) {
    std::atomic<int> inside{0};
    int most_inside = 0, calls = 0;
    reports.push_back(run_cases(cases, slow_square, {threads}, [&](const Case&, const CaseResult&) {
      most_inside = std::max(most_inside, ++inside);
      ++calls;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      --inside;
    }));
    EXPECT_EQ(most_inside, 1) << "done() must be serialised";
    EXPECT_EQ(calls, 23);
  }
  for (const auto& rep : reports) {
    ASSERT_EQ(rep.results.size(), 23u);
    EXPECT_EQ(rep.not_started, 0);
    for (int k = 0; k < 23; ++k) {
      EXPECT_EQ(rep.results[k].index, k);
      EXPECT_EQ(rep.results[k].status, CaseStatus::done);
      ASSERT_EQ(rep.results[k].metrics.size(), 2u);
      EXPECT_TRUE(same_bits(rep.results[k].metrics[0], reports[0].results[k].metrics[0]));
      EXPECT_EQ(rep.results[k].metrics[1], static_cast<double>(k * k));
    }
  }
  // With five threads, more than one worker did work.
  std::set<int> workers;
  for (const auto& r : reports[2].results) workers.insert(r.worker);
  EXPECT_GT(workers.size(), 1u);
}

TEST(SweepScheduler, AThrowingCaseIsRecordedAndTheOthersGoOn) {
  const auto cases = numbered(6);
  const auto rep = run_cases(cases,
                             [](const Case& c, const CaseContext& ctx) {
                               if (c.index == 3) throw Error("integrator gave up at t = 0.5 s");
                               return slow_square(c, ctx);
                             },
                             {2});
  ASSERT_EQ(rep.results.size(), 6u);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(rep.results[k].status, k == 3 ? CaseStatus::failed : CaseStatus::done);
  EXPECT_EQ(rep.results[3].reason, "integrator gave up at t = 0.5 s");
}

TEST(SweepScheduler, MaxCasesAndInterruptStopNewCases) {
  const auto cases = numbered(10);
  const auto rep = run_cases(cases, slow_square, {3, 4});
  EXPECT_EQ(rep.results.size(), 4u);
  EXPECT_EQ(rep.not_started, 6);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(rep.results[k].index, k);  // taken in case order

  std::atomic<bool> stop{false};
  const auto rep2 =
      run_cases(cases, slow_square, {1, -1, &stop}, [&](const Case& c, const CaseResult&) {
        if (c.index == 2) stop = true;
      });
  EXPECT_EQ(rep2.results.size(), 3u);
  EXPECT_EQ(rep2.not_started, 7);
}

TEST(SweepScheduler, AFailingDoneStopsTheSweepAndIsRethrown) {
  const auto cases = numbered(10);
  int calls = 0;
  EXPECT_THROW(run_cases(cases, slow_square, {1},
                         [&](const Case& c, const CaseResult&) {
                           ++calls;
                           if (c.index == 1) throw Error("disk full");
                         }),
               Error);
  EXPECT_EQ(calls, 2);
  EXPECT_THROW(run_cases(cases, slow_square, {0}), Error);
}

// ---------------------------------------------------------------------------------------------
// Metrics.

RunDescription one_state_run() {
  RunDescription d;
  d.model_type = "test";
  d.states = {{"q", "m", 1.0, ""}};
  d.outputs = {{"a", "m/s^2", 1.0, ""}};
  return d;
}

TEST(SweepMetrics, SinusoidStatisticsMatchClosedForms) {
  // N samples of A sin(2πk/N), k = 0 … N−1, one whole period: Σ sin² = N/2 exactly in exact
  // arithmetic (N > 2), so RMS = A/√2; Σ sin = 0 so the mean is 0; N divisible by 4 puts a
  // sample on the crest, so max |x| = A. Rounding: N = 400 terms of size ≤ A², relative error
  // ≤ N·eps ≈ 1e-13 on the sums.
  const double A = 0.0125;
  const int N = 400;
  MetricsRecorder m({parse_metric("rms(q)"), parse_metric("max_abs(q)"), parse_metric("mean(q)"),
                     parse_metric("max(a)"), parse_metric("min(a)"), parse_metric("final(q)")},
                    -1e300);
  m.begin(one_state_run());
  Vector x(1), y(1), u(0);
  for (int k = 0; k < N; ++k) {
    x[0] = A * std::sin(2 * std::numbers::pi * k / N);
    y[0] = 3.0 - k;
    m.sample(0.01 * k, x, y, u);
  }
  const auto v = m.values();
  ASSERT_EQ(v.size(), 6u);
  EXPECT_NEAR(v[0], A / std::sqrt(2.0), 1e-13 * A);
  EXPECT_NEAR(v[1], A, 1e-15 * A);
  EXPECT_NEAR(v[2], 0.0, 1e-13 * A);
  EXPECT_EQ(v[3], 3.0);
  EXPECT_EQ(v[4], 3.0 - (N - 1));
  EXPECT_EQ(v[5], x[0]);
}

TEST(SweepMetrics, FromSkipsTheTransientAndNoSampleGivesNaN) {
  MetricsRecorder m({parse_metric("max_abs(q)")}, 1.0);
  m.begin(one_state_run());
  Vector x(1), y(1), u(0);
  y[0] = 0;
  x[0] = 5.0;
  m.sample(0.5, x, y, u);  // before `from`: ignored
  EXPECT_TRUE(std::isnan(m.values()[0]));
  x[0] = -2.0;
  m.sample(1.0, x, y, u);
  EXPECT_EQ(m.values()[0], 2.0);
}

TEST(SweepMetrics, ParseAndLookupErrorsNameWhatIsExpected) {
  try {
    parse_metric("peak(ws1.y)");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown statistic 'peak'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("max_abs"), std::string::npos);
  }
  EXPECT_THROW(parse_metric("ws1.y"), Error);
  MetricsRecorder m({parse_metric("rms(qq)")}, 0.0);
  try {
    m.begin(one_state_run());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'q'"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// The sweep file.

const std::string kSweepName = std::string(VDSIM_SOURCE_DIR) + "/configs/sweeps/test.yaml";

TEST(SweepConfig, RangeAxisAndCommonSettings) {
  const io::SweepConfig sc = io::parse_sweep_config(
      "base: ../weinstock/poly552_nonlinear.yaml\n"
      "set: {simulation.duration: \"0.5 s\"}\n"
      "study: run\n"
      "axes:\n"
      "  - {key: speed, from: \"60 ft/s\", to: \"110 ft/s\", count: 6}\n"
      "  - {key: model.wheel_rail.creep.law, values: [linear, johnson_vermeulen]}\n"
      "summary: [\"max_abs(ws1.y)\"]\n"
      "output: {folder: somewhere}\n",
      kSweepName, {"integrator.rtol=1e-7"});
  ASSERT_EQ(sc.cases.size(), 12u);
  EXPECT_EQ(sc.cases[0].settings[0].value, "60 ft/s");
  EXPECT_EQ(sc.cases[11].settings[0].value, "110 ft/s");
  EXPECT_EQ(sc.cases[1].settings[1].value, "johnson_vermeulen");
  EXPECT_EQ(sc.common_overrides,
            (std::vector<std::string>{"simulation.duration=0.5 s", "integrator.rtol=1e-7"}));
  EXPECT_EQ(sc.folder, "somewhere");
  EXPECT_EQ(sc.metric_names(), (std::vector<std::string>{"speed", "max_abs(ws1.y)"}));
  EXPECT_NE(sc.fingerprint(sc.cases[0]), sc.fingerprint(sc.cases[1]));
}

// Issue 16: a case's fingerprint covers the content of the files the base config refers to
// (here a profile CSV, and one named by a case override), so a changed profile is not resumed
// from stale results.
TEST(SweepConfig, FingerprintCoversReferencedFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "vdsim_sweep_fingerprint";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
  };
  write("a.csv", "distance [m], alignment [mm]\n0, 0\n100, 1\n");
  write("b.csv", "distance [m], alignment [mm]\n0, 0\n100, 2\n");
  std::ifstream base_in(std::string(VDSIM_SOURCE_DIR) + "/configs/weinstock/poly552_damped.yaml");
  std::stringstream base;
  base << base_in.rdbuf();
  std::string text = base.str();
  text.replace(text.find("track:"), 6, "unused_track:");
  write("base.yaml", text + "\ntrack:\n  alignment: {type: file, path: a.csv}\n");
  const std::string sweep =
      "base: base.yaml\nstudy: run\naxes:\n  - {key: track.alignment.path, values: [a.csv, "
      "b.csv]}\nsummary: [\"max_abs(ws1.y)\"]\noutput: {folder: out}\n";
  const std::string name = (dir / "sweep.yaml").string();
  // Files are hashed when the fingerprint is taken (what a resumed sweep compares with the
  // stored record), so each state's fingerprints are taken at once.
  auto prints = [&] {
    const io::SweepConfig sc = io::parse_sweep_config(sweep, name);
    EXPECT_EQ(sc.cases.size(), 2u);
    return std::vector<std::string>{sc.fingerprint(sc.cases[0]), sc.fingerprint(sc.cases[1])};
  };
  const auto before = prints();
  EXPECT_EQ(before, prints());                                     // deterministic
  write("a.csv", "distance [m], alignment [mm]\n0, 0\n100, 3\n");  // the base's profile changed
  const auto after = prints();
  EXPECT_NE(before[0], after[0]);
  EXPECT_NE(before[1], after[1]);  // the base config still names a.csv
  write("b.csv", "distance [m], alignment [mm]\n0, 0\n100, 4\n");  // the second case's profile
  const auto later = prints();
  EXPECT_EQ(after[0], later[0]);
  EXPECT_NE(after[1], later[1]);
}

TEST(SweepConfig, MappingValuesPassAsFlowYaml) {
  const io::SweepConfig sc = io::parse_sweep_config(
      "base: ../manchester/vehicle1.yaml\n"
      "study: modes\n"
      "axes:\n"
      "  - key: track.alignment\n"
      "    values:\n"
      "      - {type: sinusoid, amplitude: 5 mm, wavelength: 40 m}\n"
      "      - {type: sinusoid, amplitude: 2 mm, wavelength: 25 m}\n",
      kSweepName);
  ASSERT_EQ(sc.cases.size(), 2u);
  io::SweepConfig copy = sc;
  const auto configs = io::build_cases(copy);
  ASSERT_EQ(configs.size(), 2u);
  EXPECT_NE(configs[1].attributes.at("track").find("25"), std::string::npos)
      << configs[1].attributes.at("track");
}

TEST(SweepConfig, ATypoInACaseFailsUpFrontAtItsLine) {
  io::SweepConfig sc = io::parse_sweep_config(
      "base: ../weinstock/poly552_nonlinear.yaml\n"
      "study: run\n"
      "mode: list\n"
      "cases:\n"
      "  - {speed: \"80 ft/s\"}\n"
      "  - {name: typo, model.parameters.lateral_dampin: \"100 lbf*s/ft\"}\n",
      kSweepName);
  ASSERT_EQ(sc.cases.size(), 2u);
  EXPECT_EQ(sc.cases[1].name, "c001_typo");
  try {
    io::build_cases(sc);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = all_messages(e);
    EXPECT_NE(m.find(kSweepName + ":6:"), std::string::npos) << m;
    EXPECT_NE(m.find("case c001_typo"), std::string::npos) << m;
    EXPECT_NE(m.find("lateral_damping"), std::string::npos) << m;  // the suggestion
  }
}

TEST(SweepConfig, StrictKeysAndStudyOptions) {
  auto problems = [](const std::string& text) {
    try {
      io::parse_sweep_config(text, kSweepName);
    } catch (const InputError& e) {
      return all_messages(e);
    }
    return std::string();
  };
  const std::string base = "base: ../weinstock/poly552_nonlinear.yaml\n";
  const std::string axes = "axes: [{key: speed, values: [1]}]\n";
  EXPECT_NE(problems(base + "study: run\n" + axes + "thread: 2\n").find("unknown key 'thread'"),
            std::string::npos);
  EXPECT_NE(problems(base + "study: runs\n" + axes).find("expected one of run"), std::string::npos);
  EXPECT_NE(problems(base + "study: critical_speed\n" + axes).find("needs its speed range"),
            std::string::npos);
  EXPECT_NE(problems(base + "study: {type: critical_speed, from: 30 m/s, to: 20 m/s}\n" + axes)
                .find("0 < from < to"),
            std::string::npos);
  EXPECT_NE(problems(base + "study: modes\n" + axes + "summary: [\"rms(ws1.y)\"]\n")
                .find("summary metrics are for study: run"),
            std::string::npos);
  EXPECT_NE(
      problems(base + "study: run\naxes: [{key: speed, values: [1], from: 1}]\n").find("not both"),
      std::string::npos);
  EXPECT_NE(problems(base + "study: run\naxes: [{key: speed, from: 1 m/s, to: 2 s, count: 3}]\n")
                .find("axes[0].to"),
            std::string::npos);
  EXPECT_NE(problems("base: nowhere.yaml\nstudy: run\n" + axes).find("cannot open"),
            std::string::npos);
  EXPECT_NE(problems(base + "study: run\nmode: list\n").find("needs cases"), std::string::npos);
}

TEST(SweepConfig, SummaryChannelsAreCheckedAgainstTheModel) {
  io::SweepConfig sc = io::parse_sweep_config(
      "base: ../weinstock/poly552_nonlinear.yaml\nstudy: run\n"
      "axes: [{key: speed, values: [\"80 ft/s\"]}]\nsummary: [\"max_abs(ws1.yy)\"]\n",
      kSweepName);
  try {
    io::build_cases(sc);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(all_messages(e).find("did you mean 'ws1.y'"), std::string::npos) << all_messages(e);
  }
}

// Each case of a real sweep (the nonlinear POLY552 vehicle at four speeds, 0.3 s) run on 1 and on
// 3 threads: every sample of every channel is bitwise the same. A case owns its model,
// excitation, integrator (SUNContext) and workspace; nothing is shared but const data.
TEST(SweepDeterminism, CaseResultsDoNotDependOnTheThreadCount) {
  io::SweepConfig sc = io::parse_sweep_config(
      "base: ../weinstock/poly552_nonlinear.yaml\n"
      "set: {simulation.duration: \"0.3 s\"}\n"
      "study: run\n"
      "axes: [{key: speed, from: \"60 ft/s\", to: \"120 ft/s\", count: 4}]\n",
      kSweepName);
  const auto configs = io::build_cases(sc);
  auto run_all = [&](int threads) {
    std::vector<test::MemoryRecorder> out(sc.cases.size());
    run_cases(sc.cases,
              [&](const Case& c, const CaseContext& ctx) {
                const io::RunConfig& rc = configs[c.index];
                simulate(*rc.model, *rc.excitation, rc.initial_state, rc.settings, out[c.index], {},
                         ctx.interrupt);
                return CaseResult{};
              },
              {threads});
    return out;
  };
  const auto a = run_all(1), b = run_all(3);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].t.size(), b[k].t.size());
    ASSERT_GT(a[k].t.size(), 10u);
    for (std::size_t i = 0; i < a[k].t.size(); ++i) {
      ASSERT_EQ(std::memcmp(a[k].x[i].data(), b[k].x[i].data(), sizeof(double) * a[k].x[i].size()),
                0)
          << "case " << k << " sample " << i;
      ASSERT_EQ(std::memcmp(a[k].y[i].data(), b[k].y[i].data(), sizeof(double) * a[k].y[i].size()),
                0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Records and index.

TEST(SweepRecords, RoundTripIsExact) {
  const fs::path dir = fs::temp_directory_path() / "vdsim_test_sweep_records";
  fs::remove_all(dir);
  fs::create_directories(dir);
  io::CaseRecord r;
  r.index = 4;
  r.name = "c004_speed-25_m_s";
  r.fingerprint = "0123456789abcdef";
  r.settings = {{"speed", "25 m/s"}, {"track.alignment", "{type: sinusoid, amplitude: 5 mm}"}};
  r.metric_names = {"speed", "max_abs(ws1.y)", "rms(ws1.y)"};
  r.result.status = CaseStatus::failed;
  r.result.reason = "CV_TOO_MUCH_WORK at t = 0.1 s\nstates with the largest error: ws1.y";
  r.result.metrics = {0.1 + 0.2, std::numeric_limits<double>::quiet_NaN(), 1e-300 / 3};
  r.result.file = "cases/c004.h5";
  r.result.wall_time = 1.0 / 3;
  r.result.worker = 1;
  const std::string path = (dir / "c004.record").string();
  io::write_case_record(path, r);
  EXPECT_FALSE(fs::exists(path + ".part"));
  const auto back = io::read_case_record(path);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->index, 4);
  EXPECT_EQ(back->name, r.name);
  EXPECT_EQ(back->fingerprint, r.fingerprint);
  EXPECT_EQ(back->result.status, CaseStatus::failed);
  EXPECT_EQ(back->result.reason,
            "CV_TOO_MUCH_WORK at t = 0.1 s / states with the largest error: ws1.y");
  ASSERT_EQ(back->settings.size(), 2u);
  EXPECT_EQ(back->settings[1].value, r.settings[1].value);
  ASSERT_EQ(back->result.metrics.size(), 3u);
  EXPECT_TRUE(same_bits(back->result.metrics[0], r.result.metrics[0]));
  EXPECT_TRUE(std::isnan(back->result.metrics[1]));
  EXPECT_TRUE(same_bits(back->result.metrics[2], r.result.metrics[2]));
  EXPECT_TRUE(same_bits(back->result.wall_time, r.result.wall_time));
  EXPECT_EQ(back->metric_names, r.metric_names);
  EXPECT_FALSE(io::read_case_record((dir / "absent.record").string()));

  // A truncated record (a crash between write and rename cannot leave one, but a full disk can)
  // is reported, not taken as finished.
  {
    std::ofstream out(dir / "bad.record");
    out << "# vdsim sweep case record, version 1\nindex: 2\n";
  }
  EXPECT_THROW(io::read_case_record((dir / "bad.record").string()), Error);

  // The index lists pending cases too.
  io::SweepIndex ix;
  ix.sweep_file = "test.yaml";
  ix.study = "run";
  ix.keys = {"speed"};
  ix.metric_names = r.metric_names;
  ix.metric_units = {"m/s", "m", "m"};
  ix.cases = listed({{"", {{"speed", "20 m/s"}}}, {"", {{"speed", "25 m/s"}}}});
  ix.records = {std::nullopt, r};
  io::write_sweep_index(dir.string(), ix);
  std::ifstream in(dir / "index.csv");
  std::string header, line0, line1, line2;
  std::getline(in, header);
  std::getline(in, line0);
  std::getline(in, line1);
  std::getline(in, line2);
  EXPECT_EQ(line0,
            "case,name,status,speed,speed [m/s],max_abs(ws1.y) [m],rms(ws1.y) [m],file,reason,"
            "wall_time [s],worker");
  EXPECT_EQ(line1.rfind("0,c000_speed-20_m_s,pending,\"20 m/s\",nan,nan,nan,", 0), 0u) << line1;
  EXPECT_EQ(line2.rfind("1,c001_speed-25_m_s,failed,\"25 m/s\",0.30000000000000004,nan,", 0), 0u)
      << line2;
  EXPECT_TRUE(fs::exists(dir / "index.h5"));
  EXPECT_FALSE(fs::exists(dir / "index.h5.part"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vdsim
