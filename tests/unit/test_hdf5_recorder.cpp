// Hdf5Recorder and read_run_file: round trip, failure and interruption paths, overwrite
// protection, bounded buffering, and what a killed process leaves behind.
//
// Values are compared exactly: the recorder stores doubles as IEEE binary64 and the reader
// reads them back without conversion, so any difference is a bug, not rounding.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "io/hdf5_recorder.hpp"
#include "io/run_file.hpp"
#include "support/compare.hpp"

namespace vdsim {
namespace {

namespace fs = std::filesystem;

// Output goes to the working directory (CTest runs in the build tree), one folder per test, so
// a failing test leaves its file for h5dump and tools/plot_run.py.
fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::current_path() / "hdf5_recorder_output" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

RunDescription make_run() {
  RunDescription run;
  run.model_type = "wheelset";
  run.speed = 41.6667;
  run.states = {{"ws1.y", "m", 1e-3, "lateral displacement"},
                {"ws1.psi", "rad", 1e-3, "yaw angle"},
                {"ws1.y_dot", "m/s", 1e-2, ""},
                {"ws1.psi_dot", "rad/s", 1e-2, ""}};
  run.outputs = {{"ws1.creep_force_y", "N", 1e3, ""}, {"ws1.flange_gap_left", "m", 1e-3, ""}};
  run.inputs = {{"ws1.alignment", "m", 1.0, ""}};
  run.config_file = "configs/wheelset.yaml";
  run.config_text = "model:\n  type: wheelset  # ü\nrun:\n  t_end: 5 s\n";
  run.version = "0.1.0-test";
  run.integrator = "cvode-bdf";
  run.attributes = {{"rtol", "1e-6"}, {"excitation", "none"}};
  return run;
}

// Synthetic samples with all bits significant, so an off-by-one row or a transposed column
// cannot pass an exact comparison.
double value(long i, int j) {
  return std::sin(0.001 * i + 0.7 * j) * std::pow(10.0, j % 3) + j;
}

struct Fed {
  Eigen::VectorXd time;
  Eigen::MatrixXd x, y, u;
};

Fed feed(Recorder& rec, long n, double t0 = 0.0) {
  Fed f{Eigen::VectorXd(n), Eigen::MatrixXd(n, 4), Eigen::MatrixXd(n, 2), Eigen::MatrixXd(n, 1)};
  for (long i = 0; i < n; ++i) {
    f.time[i] = t0 + 1e-3 * i;
    for (int j = 0; j < 4; ++j) f.x(i, j) = value(i, j);
    for (int j = 0; j < 2; ++j) f.y(i, j) = value(i, 10 + j);
    f.u(i, 0) = value(i, 20);
    rec.sample(f.time[i], f.x.row(i).transpose(), f.y.row(i).transpose(), f.u.row(i).transpose());
  }
  return f;
}

RunSummary summary_for(const Fed& f, RunStatus status, std::string reason) {
  RunSummary s;
  s.status = status;
  s.stop_reason = std::move(reason);
  s.t_start = f.time[0];
  s.t_end = 10.0;
  s.t_reached = f.time[f.time.size() - 1];
  s.samples = f.time.size();
  s.wall_time = 1.25;
  s.statistics.steps = 1234;
  s.statistics.rhs_evaluations = 5678;
  s.statistics.jacobian_evaluations = 12;
  s.statistics.error_test_failures = 3;
  s.statistics.nonlinear_iterations = 2345;
  s.statistics.nonlinear_convergence_failures = 1;
  s.statistics.restarts = 2;
  s.statistics.last_step = 1.5e-4;
  s.statistics.last_order = 3;
  s.last_state = f.x.row(f.x.rows() - 1).transpose();
  return s;
}

TEST(Hdf5Recorder, RoundTripOverSeveralChunks) {
  const fs::path file = test_dir() / "run.h5";
  RunDescription run = make_run();
  // Longer than the 64 KiB an attribute may hold, to prove the config text is a dataset.
  std::string big = "# generated\n";
  while (big.size() < 100000) big += "key_" + std::to_string(big.size()) + ": 1.0  # comment\n";
  run.config_text = big;

  Fed f;
  {
    Hdf5Recorder rec(file.string(), {.chunk_rows = 1024});
    rec.begin(run);
    EXPECT_TRUE(fs::exists(rec.part_path()));
    f = feed(rec, 5000);  // four full blocks and a partial one
    rec.event(0.5, "ws1.flange_left", +1);
    rec.event(0.75, "ws1.flange_left", -1);
    rec.event(1.0, "stop", 0);
    rec.finish(summary_for(f, RunStatus::completed, "completed"));
    EXPECT_EQ(rec.samples_written(), 5000);
  }
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".part"));

  const RunFile rf = read_run_file(file.string());
  ASSERT_EQ(rf.samples(), 5000);
  EXPECT_TRUE(rf.time == f.time);
  EXPECT_TRUE(rf.states == f.x);
  EXPECT_TRUE(rf.outputs == f.y);
  EXPECT_TRUE(rf.inputs == f.u);
  EXPECT_EQ(rf.state_names,
            (std::vector<std::string>{"ws1.y", "ws1.psi", "ws1.y_dot", "ws1.psi_dot"}));
  EXPECT_EQ(rf.state_units, (std::vector<std::string>{"m", "rad", "m/s", "rad/s"}));
  EXPECT_EQ(rf.output_names,
            (std::vector<std::string>{"ws1.creep_force_y", "ws1.flange_gap_left"}));
  EXPECT_EQ(rf.output_units, (std::vector<std::string>{"N", "m"}));
  EXPECT_EQ(rf.input_names, (std::vector<std::string>{"ws1.alignment"}));
  EXPECT_EQ(rf.input_units, (std::vector<std::string>{"m"}));

  EXPECT_TRUE(rf.column("ws1.psi") == f.x.col(1));
  EXPECT_TRUE(rf.column("ws1.flange_gap_left") == f.y.col(1));
  EXPECT_TRUE(rf.column("ws1.alignment") == f.u.col(0));
  EXPECT_EQ(rf.unit("ws1.y_dot"), "m/s");

  EXPECT_EQ(rf.text("status"), "completed");
  EXPECT_EQ(rf.text("stop_reason"), "completed");
  EXPECT_EQ(rf.text("model_type"), "wheelset");
  EXPECT_EQ(rf.text("config_file"), "configs/wheelset.yaml");
  EXPECT_EQ(rf.text("integrator"), "cvode-bdf");
  EXPECT_EQ(rf.text("vdsim_version"), "0.1.0-test");
  EXPECT_EQ(rf.text("rtol"), "1e-6");
  EXPECT_EQ(rf.text("excitation"), "none");
  EXPECT_FALSE(rf.text("created").empty());
  EXPECT_EQ(rf.number("speed"), 41.6667);
  EXPECT_EQ(rf.number("samples"), 5000);
  EXPECT_EQ(rf.number("events"), 3);
  EXPECT_EQ(rf.number("t_start"), 0.0);
  EXPECT_EQ(rf.number("t_end"), 10.0);
  EXPECT_EQ(rf.number("t_reached"), f.time[4999]);
  EXPECT_EQ(rf.number("wall_time"), 1.25);
  EXPECT_EQ(rf.config_text, big);
  EXPECT_TRUE(rf.last_state == f.x.row(4999).transpose());

  EXPECT_EQ(rf.solver.size(), 9u);
  EXPECT_EQ(rf.solver.at("steps"), 1234);
  EXPECT_EQ(rf.solver.at("rhs_evaluations"), 5678);
  EXPECT_EQ(rf.solver.at("jacobian_evaluations"), 12);
  EXPECT_EQ(rf.solver.at("error_test_failures"), 3);
  EXPECT_EQ(rf.solver.at("nonlinear_iterations"), 2345);
  EXPECT_EQ(rf.solver.at("nonlinear_convergence_failures"), 1);
  EXPECT_EQ(rf.solver.at("restarts"), 2);
  EXPECT_EQ(rf.solver.at("last_step"), 1.5e-4);
  EXPECT_EQ(rf.solver.at("last_order"), 3);

  ASSERT_EQ(rf.events.size(), 3u);
  EXPECT_EQ(rf.events[0].t, 0.5);
  EXPECT_EQ(rf.events[0].name, "ws1.flange_left");
  EXPECT_EQ(rf.events[0].direction, 1);
  EXPECT_EQ(rf.events[1].direction, -1);
  EXPECT_EQ(rf.events[2].name, "stop");
}

TEST(Hdf5Recorder, BufferNeverExceedsOneBlock) {
  const fs::path file = test_dir() / "run.h5";
  Hdf5Recorder rec(file.string(), {.chunk_rows = 100});
  rec.begin(make_run());
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(4), y = Eigen::VectorXd::Ones(2),
                        u = Eigen::VectorXd::Ones(1);
  for (long i = 0; i < 1050; ++i) {
    rec.sample(1e-3 * i, x, y, u);
    ASSERT_LE(rec.buffered_rows(), 100u) << "at sample " << i;
    // Everything not buffered is already in the file.
    ASSERT_EQ(rec.samples_written() + static_cast<long>(rec.buffered_rows()), i + 1);
  }
  EXPECT_EQ(rec.max_buffered_rows(), 100u);
  EXPECT_EQ(rec.samples_written(), 1000);
  RunSummary s;
  rec.finish(s);
  EXPECT_EQ(read_run_file(file.string()).samples(), 1050);
}

TEST(Hdf5Recorder, FlushEveryWritesSmallerBlocks) {
  const fs::path file = test_dir() / "run.h5";
  Hdf5Recorder rec(file.string(), {.chunk_rows = 1024, .flush_every = 10});
  rec.begin(make_run());
  feed(rec, 25);
  EXPECT_EQ(rec.samples_written(), 20);
  EXPECT_EQ(rec.buffered_rows(), 5u);
  rec.finish(RunSummary{});
  EXPECT_EQ(read_run_file(file.string()).samples(), 25);
}

TEST(Hdf5Recorder, FailedRunKeepsSamplesAndReason) {
  const fs::path file = test_dir() / "run.h5";
  Fed f;
  {
    Hdf5Recorder rec(file.string());
    rec.begin(make_run());
    f = feed(rec, 1500);
    rec.finish(summary_for(f, RunStatus::failed,
                           "CVODE failed at t = 1.499 s: CV_CONV_FAILURE (ws1.y_dot)"));
  }
  const RunFile rf = read_run_file(file.string());
  EXPECT_EQ(rf.samples(), 1500);
  EXPECT_TRUE(rf.states == f.x);
  EXPECT_EQ(rf.text("status"), "failed");
  EXPECT_EQ(rf.text("stop_reason"), "CVODE failed at t = 1.499 s: CV_CONV_FAILURE (ws1.y_dot)");
  EXPECT_EQ(rf.number("t_reached"), f.time[1499]);
}

TEST(Hdf5Recorder, InterruptedRunSaysSo) {
  const fs::path file = test_dir() / "run.h5";
  Hdf5Recorder rec(file.string());
  rec.begin(make_run());
  const Fed f = feed(rec, 10);
  RunSummary s = summary_for(f, RunStatus::interrupted, "interrupted by SIGINT");
  s.integrator = "rk4";  // the summary's integrator name wins over the description's
  rec.finish(s);
  const RunFile rf = read_run_file(file.string());
  EXPECT_EQ(rf.text("status"), "interrupted");
  EXPECT_EQ(rf.text("stop_reason"), "interrupted by SIGINT");
  EXPECT_EQ(rf.text("integrator"), "rk4");
  EXPECT_EQ(rf.samples(), 10);
}

TEST(Hdf5Recorder, ExistingFileIsKeptUnlessOverwrite) {
  const fs::path file = test_dir() / "run.h5";
  std::ofstream(file) << "precious";
  try {
    Hdf5Recorder rec(file.string());
    FAIL() << "expected vdsim::Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("--force"), std::string::npos) << msg;
  }
  {
    std::ifstream in(file);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "precious");
  }

  Hdf5Recorder rec(file.string(), {.overwrite = true});
  rec.begin(make_run());
  feed(rec, 3);
  rec.finish(RunSummary{});
  EXPECT_EQ(read_run_file(file.string()).samples(), 3);
}

TEST(Hdf5Recorder, MissingDirectoryIsReportedAtConstruction) {
  const fs::path file = test_dir() / "no_such_dir" / "run.h5";
  try {
    Hdf5Recorder rec(file.string());
    FAIL() << "expected vdsim::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

// HDF5 errors become vdsim::Error with the file name and HDF5's reason, and HDF5 prints
// nothing itself (its automatic error stack printing is off).
TEST(Hdf5Recorder, Hdf5ErrorsBecomeErrorsNamingTheFile) {
  const fs::path dir = test_dir() / "vanishes";
  fs::create_directories(dir);
  Hdf5Recorder rec((dir / "run.h5").string());
  fs::remove_all(dir);  // after the constructor's checks, before the file is created
  ::testing::internal::CaptureStderr();
  try {
    rec.begin(make_run());
    ADD_FAILURE() << "expected vdsim::Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("run.h5.part"), std::string::npos) << msg;
    EXPECT_NE(msg.find("creating the file"), std::string::npos) << msg;
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  rec.finish(RunSummary{});  // a recorder whose begin() failed ignores the rest of the run
}

TEST(Hdf5Recorder, DestructionWithoutFinishLeavesReadableFile) {
  const fs::path file = test_dir() / "run.h5";
  Fed f;
  {
    Hdf5Recorder rec(file.string(), {.chunk_rows = 256});
    rec.begin(make_run());
    f = feed(rec, 600);  // two blocks written, 88 rows still buffered
    rec.event(0.1, "contact", 1);
  }
  const RunFile rf = read_run_file(file.string());
  EXPECT_EQ(rf.text("status"), "incomplete");
  EXPECT_NE(rf.text("stop_reason").find("finish()"), std::string::npos);
  EXPECT_EQ(rf.samples(), 600);
  EXPECT_TRUE(rf.states == f.x);
  EXPECT_EQ(rf.events.size(), 1u);
  EXPECT_EQ(rf.number("t_reached"), f.time[599]);
  EXPECT_TRUE(rf.last_state == f.x.row(599).transpose());
}

// A process killed mid-run (SIGKILL: no destructor, no close) leaves the .part file with every
// block written so far, and /meta says the run never finished.
TEST(Hdf5Recorder, KilledProcessLeavesReadablePartFile) {
  const fs::path file = test_dir() / "run.h5";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // The child must never return into the test runner.
    try {
      Hdf5Recorder rec(file.string(), {.chunk_rows = 1000});
      rec.begin(make_run());
      feed(rec, 2500);
      raise(SIGKILL);  // no destructor, no close
    } catch (...) {
    }
    _exit(3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited instead of being killed";
  EXPECT_FALSE(fs::exists(file));
  const RunFile rf = read_run_file(file.string() + ".part");
  EXPECT_EQ(rf.text("status"), "running");
  EXPECT_EQ(rf.samples(), 2000);  // the two flushed blocks; the buffered 500 rows are lost
  EXPECT_EQ(rf.column("ws1.y")[1999], value(1999, 0));
}

TEST(Hdf5Recorder, FinishWithoutBeginRecordsTheReason) {
  const fs::path file = test_dir() / "run.h5";
  Hdf5Recorder rec(file.string());
  RunSummary s;
  s.status = RunStatus::failed;
  s.stop_reason = "configs/x.yaml:3:5: model.type: unknown model 'wheelsett'";
  rec.finish(s);
  const RunFile rf = read_run_file(file.string());
  EXPECT_EQ(rf.text("status"), "failed");
  EXPECT_EQ(rf.text("stop_reason"), s.stop_reason);
  EXPECT_EQ(rf.samples(), 0);
  EXPECT_TRUE(rf.channel_names().empty());
}

TEST(Hdf5Recorder, MisuseIsReported) {
  const fs::path file = test_dir() / "run.h5";
  Hdf5Recorder rec(file.string());
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(4), y = Eigen::VectorXd::Zero(2),
                        u = Eigen::VectorXd::Zero(1);
  EXPECT_THROW(rec.sample(0.0, x, y, u), Error);  // before begin
  rec.begin(make_run());
  EXPECT_THROW(rec.begin(make_run()), Error);
  EXPECT_THROW(rec.sample(0.0, Eigen::VectorXd::Zero(3), y, u), Error);  // wrong size
  rec.finish(RunSummary{});
  EXPECT_THROW(rec.finish(RunSummary{}), Error);
  EXPECT_THROW(rec.sample(0.0, x, y, u), Error);  // after finish
}

TEST(Hdf5Recorder, ReservedAttributeNameIsRejected) {
  const fs::path file = test_dir() / "run.h5";
  Hdf5Recorder rec(file.string());
  RunDescription run = make_run();
  run.attributes["status"] = "mine";
  EXPECT_THROW(rec.begin(run), Error);
  EXPECT_FALSE(fs::exists(rec.part_path()));  // nothing half-made is left behind
}

TEST(Hdf5Recorder, RunWithoutInputsOrOutputs) {
  const fs::path file = test_dir() / "run.h5";
  RunDescription run = make_run();
  run.outputs.clear();
  run.inputs.clear();
  Hdf5Recorder rec(file.string(), {.chunk_rows = 7, .deflate = 0});
  rec.begin(run);
  const Eigen::VectorXd none(0);
  for (int i = 0; i < 20; ++i) rec.sample(i, Eigen::VectorXd::Constant(4, i), none, none);
  rec.finish(RunSummary{});
  const RunFile rf = read_run_file(file.string());
  EXPECT_EQ(rf.samples(), 20);
  EXPECT_EQ(rf.outputs.rows(), 20);
  EXPECT_EQ(rf.outputs.cols(), 0);
  EXPECT_EQ(rf.inputs.cols(), 0);
  EXPECT_EQ(rf.column("ws1.psi")[19], 19.0);
}

TEST(RunFile, UnknownChannelNamesTheClosestMatch) {
  const fs::path file = test_dir() / "run.h5";
  {
    Hdf5Recorder rec(file.string());
    rec.begin(make_run());
    feed(rec, 5);
    rec.finish(RunSummary{});
  }
  const RunFile rf = read_run_file(file.string());
  EXPECT_TRUE(rf.has_column("ws1.y"));
  EXPECT_FALSE(rf.has_column("ws1.yy"));
  try {
    rf.column("ws1.yy");
    FAIL() << "expected vdsim::Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'ws1.yy'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'ws1.y'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ws1.alignment"), std::string::npos) << msg;  // lists the channels
  }
  EXPECT_THROW(rf.text("no_such_key"), Error);
}

TEST(RunFile, ClearErrorsForBadFiles) {
  const fs::path dir = test_dir();
  try {
    read_run_file((dir / "missing.h5").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5': no such file"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "text.h5") << "time,ws1.y\n0,1\n";
  try {
    read_run_file((dir / "text.h5").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos) << e.what();
  }
}

// An HDF5 file that is not a run file. The test binary does not see the HDF5 headers (the
// recorder keeps them private), so h5py makes the file; skipped when it is not installed.
TEST(RunFile, MissingDatasetIsNamed) {
  const fs::path file = test_dir() / "other.h5";
  const std::string cmd = "/usr/bin/python3 -c \"import h5py; f = h5py.File('" + file.string() +
                          "', 'w'); f['time'] = [0.0, 1.0]\" 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "python3 with h5py is not available";
  try {
    read_run_file(file.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no dataset '/states'"), std::string::npos) << e.what();
  }
}

// Issue 16: a run that fails while it is being set up (another recorder refused its channels,
// after this one's begin()) must not replace an existing file with an empty stub.
TEST(Hdf5Recorder, DestructionWithoutSamplesKeepsTheExistingFile) {
  const fs::path file = test_dir() / "kept.h5";
  { std::ofstream(file) << "the user's earlier results"; }
  {
    Hdf5Recorder rec(file.string(), {.overwrite = true});
    rec.begin(make_run());
  }
  std::ifstream in(file);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "the user's earlier results");
  EXPECT_FALSE(fs::exists(file.string() + ".part"));
}

// Issue 16: the hook runs on the complete .part file before the rename (vdsim run stores
// /ride_indices there), and /distance = start_distance + speed × time with unit attributes.
TEST(Hdf5Recorder, BeforeRenameHookSeesThePartFileAndDistanceIsWritten) {
  const fs::path file = test_dir() / "hooked.h5";
  std::string seen;
  bool final_existed = true;
  {
    Hdf5Recorder rec(file.string(), {.overwrite = true, .before_rename = [&](const std::string& p) {
                                       seen = p;
                                       final_existed = fs::exists(file);
                                     }});
    fs::remove(file);
    RunDescription d = make_run();
    d.speed = 2.0;
    d.start_distance = 10.0;
    rec.begin(d);
    feed(rec, 5);
    rec.finish(RunSummary{});
  }
  EXPECT_EQ(seen, file.string() + ".part");
  EXPECT_FALSE(final_existed);
  const RunFile rf = read_run_file(file.string());
  ASSERT_EQ(rf.distance.size(), rf.time.size());
  for (Eigen::Index i = 0; i < rf.time.size(); ++i)
    EXPECT_DOUBLE_EQ(rf.distance[i], 10.0 + 2.0 * rf.time[i]);  // exact formula, same arithmetic
  EXPECT_EQ(rf.text("speed_unit"), "m/s");
  EXPECT_EQ(rf.text("t_end_unit"), "s");
}

}  // namespace
}  // namespace vdsim
