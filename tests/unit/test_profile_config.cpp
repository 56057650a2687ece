// Irregularity profiles in configs: the new track types (random, cosine_bump, pothole, hdf5,
// band-passed files, the coherent road pair) load with their parameters recorded, and every
// mistake is an error with file:line:column and the key path (asserted on the text); the spec of
// `vdsim profile generate` shares the reader.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>

#include "core/errors.hpp"
#include "excitation/generate.hpp"
#include "io/profile_files.hpp"
#include "io/profile_spec.hpp"
#include "io/run_config.hpp"
#include "support/compare.hpp"

namespace vdsim {
namespace {

constexpr double pi = std::numbers::pi;

// 10 lines; a `track:` block appended starts at line 11. 2 s at 60 mph = 53.6 m of track.
const std::string kBase = R"(model:
  type: kinematic_wheelset
  parameters:
    rolling_radius: "17 in"
    contact_half_distance: "28.25 in"
    conicity: 0.05
speed: "60 mph"
simulation:
  duration: "2 s"
  output_interval: "0.01 s"
)";

std::string errors_of(const std::string& text, const std::string& name = "test.yaml") {
  try {
    io::parse_run_config(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string dir() {
  return ::testing::TempDir();
}

TEST(ProfileConfig, RandomTrackIsGeneratedAndDescribed) {
  const auto rc = io::parse_run_config(
      kBase +
          "track:\n"
          "  alignment: {type: random, spectrum: fra:4, band: [\"300 m\", \"1.5 m\"], seed: 3,\n"
          "              length: \"100 m\"}\n"
          "  vertical: {type: random, spectrum: {type: iso8608, class: C}, band: [0.5, 50],\n"
          "             method: cosines, components: 200}\n",
      "test.yaml");
  const Profile* a = rc.excitation->find("alignment");
  ASSERT_NE(a, nullptr);
  const auto* grid = dynamic_cast<const GridProfile*>(a);
  ASSERT_NE(grid, nullptr);
  EXPECT_DOUBLE_EQ(grid->dx(), 1.5 / 8);  // default: λ_min / 8
  EXPECT_DOUBLE_EQ(a->begin(), 0.0);
  EXPECT_NEAR(a->end(), 100.0, 0.1875);
  for (const char* part :
       {"FRA class 4, alignment", "wavelengths 1.5 … 300 m", "seed 3", "inverse FFT (Hermitian"})
    EXPECT_NE(a->describe().find(part), std::string::npos) << part << " in " << a->describe();
  // Cosines without dx: the exact sum, defined everywhere; default seed 1 + index(vertical) = 2.
  const Profile* v = rc.excitation->find("vertical");
  ASSERT_NE(dynamic_cast<const CosineSumProfile*>(v), nullptr);
  EXPECT_NE(v->describe().find("200 random-phase cosines"), std::string::npos) << v->describe();
  EXPECT_NE(v->describe().find("seed 2"), std::string::npos);
  EXPECT_NE(v->describe().find("ISO 8608 G_d(n0) = 0.000256 m^3"), std::string::npos);
  // The run file's /meta/track gets the descriptions.
  EXPECT_NE(rc.attributes.at("track").find("inverse FFT"), std::string::npos);
}

TEST(ProfileConfig, FeaturesAndSums) {
  const auto rc = io::parse_run_config(
      kBase +
          "track:\n"
          "  alignment:\n"
          "    type: sum\n"
          "    parts:\n"
          "      - {type: random, spectrum: german-low, band: [\"0.5 m\", \"80 m\"], length: \"60 "
          "m\"}\n"
          "      - {type: cosine_bump, height: \"2 cm\", at: \"20 m\", length: \"1 m\"}\n"
          "      - {type: pothole, depth: \"3 cm\", at: \"40 m\", length: \"0.8 m\"}\n",
      "test.yaml");
  const Profile* p = rc.excitation->find("alignment");
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p->describe().find("cosine bump height 0.02 m"), std::string::npos) << p->describe();
  EXPECT_NE(p->describe().find("pothole depth 0.03 m, length 0.8 m (edges 0.2 m)"),
            std::string::npos);  // edge defaults to length / 4
  const std::string e =
      errors_of(kBase +
                "track:\n"
                "  alignment: {type: pothole, depth: 1, at: 2, length: 1, edge: 0.9}\n");
  EXPECT_NE(e.find("test.yaml:12:64: track.alignment.edge: must be in (0, length/2] = (0, 0.5] m, "
                   "got 0.9"),
            std::string::npos)
      << e;
  const std::string e2 =
      errors_of(kBase + "track:\n  alignment: {type: cosine_bump, height: 1, at: 2}\n");
  EXPECT_NE(e2.find("track.alignment.length: missing required key"), std::string::npos) << e2;
}

TEST(ProfileConfig, AnyProfileFadesIn) {
  const auto rc = io::parse_run_config(kBase +
                                           "track:\n"
                                           "  start: \"30 m\"\n"
                                           "  alignment:\n"
                                           "    type: random\n"
                                           "    spectrum: fra:4\n"
                                           "    band: [\"1.5 m\", \"300 m\"]\n"
                                           "    length: \"2 km\"\n"
                                           "    fade_in: {from: \"30 m\", length: \"100 m\"}\n",
                                       "test.yaml");
  const Profile* p = rc.excitation->find("alignment");
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p->describe().find("faded in over 30"), std::string::npos) << p->describe();
  EXPECT_EQ(p->at(30.0).value, 0.0);
  EXPECT_EQ(p->at(-5.0).value, 0.0);  // behind the profile's start: still defined (zero)
  EXPECT_NE(p->at(500.0).value, 0.0);
  const std::string e =
      errors_of(kBase +
                "track:\n  alignment: {type: sinusoid, amplitude: 1, wavelength: 9, fade_in: "
                "{length: \"-2 m\", form: 3}}\n");
  EXPECT_NE(e.find("track.alignment.fade_in.length: must be > 0 m, got -2"), std::string::npos)
      << e;
  EXPECT_NE(e.find("track.alignment.fade_in.form: unknown key 'form' (did you mean 'from'?)"),
            std::string::npos)
      << e;
}

TEST(ProfileConfig, RoadPairFromOneBlock) {
  const std::string road =
      kBase +
      "track:\n"
      "  left: &road\n"
      "    type: random\n"
      "    spectrum: iso8608:C\n"
      "    band: [\"0.3 m\", \"50 m\"]\n"
      "    length: \"100 m\"\n"
      "    coherence: {track_width: \"1.6 m\", omega_p: 1.0, a: 1, w: 2, p: 1}\n"
      "  right: *road\n";
  const auto rc = io::parse_run_config(road, "test.yaml");
  const Profile* l = rc.excitation->find("left");
  const Profile* r = rc.excitation->find("right");
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr);
  EXPECT_NE(l->describe().find("left track of a coherent road pair"), std::string::npos);
  EXPECT_NE(r->describe().find("right track of a coherent road pair"), std::string::npos);
  EXPECT_NE(l->describe().find("seed 5"), std::string::npos) << l->describe();  // 1 + index(left)
  EXPECT_NE(r->describe().find("seed 5"), std::string::npos) << r->describe();
  EXPECT_NE(l->describe().find("B = 1.6 m"), std::string::npos);
  // The two tracks are the pair generated by the library with that seed.
  RandomProfileSpec s;
  s.spectrum = std::make_shared<Iso8608Spectrum>(Iso8608Spectrum::from_class('C'));
  s.Omega_min = 2 * pi / 50;
  s.Omega_max = 2 * pi / 0.3;
  s.length = 100;
  s.dx = 0.3 / 8;
  s.seed = 5;
  Coherence c;
  c.track_width = 1.6;
  c.omega_p = 1.0;
  const ProfilePair pair = generate_road_pair(s, c);
  for (double x : {0.0, 13.3, 77.7}) {
    EXPECT_DOUBLE_EQ(l->at(x).value, pair.left->at(x).value);
    EXPECT_DOUBLE_EQ(r->at(x).value, pair.right->at(x).value);
    EXPECT_NE(l->at(x).value, r->at(x).value);
  }
}

TEST(ProfileConfig, RandomMistakesNameKeyAndLine) {
  auto track = [](const std::string& body) {
    return kBase + "track:\n  alignment: " + body + "\n";
  };
  std::string e =
      errors_of(track("{type: random, spectrum: fra:4, band: [1.5, 300], length: 100, seeds: 2}"));
  EXPECT_NE(e.find("test.yaml:12:77: track.alignment.seeds: unknown key 'seeds' (did you mean "
                   "'seed'?)"),
            std::string::npos)
      << e;
  e = errors_of(track("{type: random, spectrum: fra:4, band: [1.5, 300], length: 100, dx: 1}"));
  EXPECT_NE(e.find("test.yaml:12:81: track.alignment.dx: dx = 1 m is too coarse for the shortest "
                   "wavelength 1.5 m: need dx <= 0.75 m"),
            std::string::npos)
      << e;
  e = errors_of(track("{type: random, spectrum: fra:9, band: [1.5, 300], length: 100}"));
  EXPECT_NE(e.find("track.alignment.spectrum: 'fra:9': FRA track class must be 1 … 6, got 9"),
            std::string::npos)
      << e;
  e = errors_of(track("{type: random, spectrum: fra:4, band: [1.5], length: 100}"));
  EXPECT_NE(e.find("track.alignment.band: expected two different positive wavelengths"),
            std::string::npos)
      << e;
  e = errors_of(track("{type: random, spectrum: fra:4, band: [1.5, 300]}"));
  EXPECT_NE(e.find("track.alignment.type: a generated profile on a grid needs its length"),
            std::string::npos)
      << e;
  e = errors_of(
      track("{type: random, spectrum: fra:4, band: [1.5, 300], length: 9, components: 5}"));
  EXPECT_NE(e.find("track.alignment.components: is for method: cosines"), std::string::npos) << e;
  e = errors_of(
      track("{type: random, spectrum: german-low:cross_level, band: [1.5, 300], length: 9}"));
  EXPECT_NE(
      e.find("is a spectrum of an angle (rad^2/(rad/m)); it fits the cross_level channel only"),
      std::string::npos)
      << e;
  e =
      errors_of(track("{type: random, spectrum: fra:4, band: [1.5, 300], length: 9, "
                      "coherence: {track_width: 1.5, omega_p: 1}}"));
  EXPECT_NE(e.find("track.alignment.coherence: a coherence generates the road's left and right "
                   "tracks together"),
            std::string::npos)
      << e;
  e = errors_of(kBase +
                "track:\n  left: {type: random, spectrum: iso8608:C, band: [0.5, 50], "
                "length: 60, coherence: {track_width: 1.5, omega_pp: 1}}\n");
  EXPECT_NE(e.find("track.left.coherence.omega_p: missing required key"), std::string::npos) << e;
  EXPECT_NE(e.find("track.left.coherence.omega_pp: unknown key 'omega_pp' (did you mean "
                   "'omega_p'?)"),
            std::string::npos)
      << e;
  e =
      errors_of(track("{type: random, spectrum: {type: iso8608, class: C, gd_n0: 1e-4}, band: "
                      "[1.5, 300], length: 9}"));
  EXPECT_NE(e.find("track.alignment.spectrum.class: give either class"), std::string::npos) << e;
  // A profile shorter than the run: the coverage message of the excitation layer, as for files.
  e = errors_of(track("{type: random, spectrum: fra:4, band: [1.5, 300], length: 20}"));
  EXPECT_NE(e.find("the 'alignment' profile covers 0 … 19.875 m"), std::string::npos) << e;
}

TEST(ProfileConfig, Hdf5AndBandPassedFiles) {
  // 200 m of a 20 m wave plus a 1 m one, at 0.1 m, as HDF5 (metres) and CSV.
  io::ProfileTable t;
  t.names = {"distance", "alignment"};
  t.units = {"m", "mm"};
  t.columns.assign(2, {});
  for (int i = 0; i <= 2000; ++i) {
    const double s = 0.1 * i;
    t.columns[0].push_back(s);
    t.columns[1].push_back(0.004 * std::sin(2 * pi * s / 20) + 0.001 * std::sin(2 * pi * s));
  }
  io::write_profile_hdf5(dir() + "/meas.h5", t, {"test"}, true);
  io::write_profile_csv(dir() + "/meas.csv", t, {"test"}, true);
  const std::string yaml = dir() + "/test.yaml";
  for (const std::string node :
       {"{type: hdf5, path: meas.h5, band: [\"5 m\", \"50 m\"], band_taper: 0.2}",
        "{type: file, path: meas.csv, band: [\"5 m\", \"50 m\"], band_taper: 0.2, resample: "
        "0.05}"}) {
    const auto rc = io::parse_run_config(kBase + "track:\n  alignment: " + node + "\n", yaml);
    const Profile* p = rc.excitation->find("alignment");
    ASSERT_NE(p, nullptr) << node;
    EXPECT_NE(p->describe().find("band-passed to wavelengths 5 … 50 m"), std::string::npos)
        << p->describe();
    // 1 m removed, 20 m kept: with the taper the end ringing is < 0.5 % beyond 3 λ_max = 150 m
    // ... this record is only 200 m, so look at its middle 80 … 120 m (≥ 1.6 λ_max from the
    // ends: a few % there, see test_profile_files).
    for (double x = 80; x < 120; x += 1.3)
      EXPECT_NEAR(p->at(x).value, 0.004 * std::sin(2 * pi * x / 20), 2e-4) << node << " at " << x;
  }
  std::string e =
      errors_of(kBase + "track:\n  alignment: {type: hdf5, path: meas.h5, dataset: prof}\n", yaml);
  EXPECT_NE(e.find("meas.h5: no dataset '/prof'; the file has: /profile (set dataset: to choose "
                   "one)"),
            std::string::npos)
      << e;
  e = errors_of(kBase + "track:\n  alignment: {type: hdf5, path: meas.h5, column: vertical}\n",
                yaml);
  EXPECT_NE(e.find("no column 'vertical'"), std::string::npos) << e;
  {
    std::ofstream f(dir() + "/gap.csv");
    f << "distance [m], alignment [mm]\n0, 0\n1, 1\n2, 0\n90, 1\n91, 0\n92, 1\n";
  }
  e = errors_of(kBase + "track:\n  alignment: {type: file, path: gap.csv}\n", yaml);
  EXPECT_NE(e.find("test.yaml:12:33: track.alignment.path: in profile "), std::string::npos) << e;
  EXPECT_NE(e.find("gap.csv:5: distance: a gap of 88 m"), std::string::npos) << e;
}

TEST(GenerateSpec, ChannelsDefaultsAndErrors) {
  const std::string p = dir() + "/spec.yaml";
  {
    std::ofstream f(p);
    f << "description: test\nlength: \"2 km\"\ndx: \"0.25 m\"\nseed: 10\nchannels:\n"
         "  gauge: {type: random, spectrum: fra:5, band: [1.5, 300]}\n"
         "  alignment: {type: random, spectrum: fra:5, band: [1.5, 300], method: cosines}\n"
         "  vertical: {type: cosine_bump, height: 0.01, at: 100, length: 2}\n";
  }
  const io::GenerateSpec g = io::load_generate_spec(p);
  ASSERT_EQ(g.channels, (std::vector<std::string>{"alignment", "vertical", "gauge"}));
  EXPECT_DOUBLE_EQ(g.dx, 0.25);
  EXPECT_NE(g.profiles[0]->describe().find("seed 10,"), std::string::npos);  // 10 + 0
  EXPECT_NE(g.profiles[0]->describe().find("sampled onto the grid"), std::string::npos);
  EXPECT_NE(g.profiles[2]->describe().find("seed 13,"), std::string::npos);  // 10 + 3
  const auto* gauge = dynamic_cast<const GridProfile*>(g.profiles[2].get());
  ASSERT_NE(gauge, nullptr);
  EXPECT_DOUBLE_EQ(gauge->dx(), 0.25);  // the spec's grid, not λ_min/8
  EXPECT_EQ(gauge->values().size(), 8001u);
  // Overrides, unknown channels, uncovered output.
  const io::GenerateSpec g2 = io::load_generate_spec(p, {"seed=20"});
  EXPECT_NE(g2.profiles[0]->describe().find("seed 20,"), std::string::npos);
  // The errors of a spec written to `p` (load_generate_spec must refuse it).
  auto errors_of_spec = [&](const std::string& channels) {
    {
      std::ofstream f(p);
      f << "length: \"2 km\"\ndx: \"0.25 m\"\nchannels:\n" << channels;
    }
    try {
      io::load_generate_spec(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted: " << channels;
    return std::string();
  };
  const std::string short_gauge =
      "  gauge: {type: random, spectrum: fra:5, band: [1.5, 300], length: \"1 km\"}\n";
  std::string m = errors_of_spec("  alignmnt: {type: random, spectrum: fra:5, band: [1.5, 300]}\n" +
                                 short_gauge);
  EXPECT_NE(m.find("spec.yaml:4:3: channels.alignmnt: unknown channel 'alignmnt' (did you mean "
                   "'alignment'?)"),
            std::string::npos)
      << m;
  // The cheap error stops the (expensive) generation, so the coverage of gauge, which needs
  // the generated profile, is not checked yet (issue 16: cheap validation first).
  EXPECT_EQ(m.find("channels.gauge: the profile covers"), std::string::npos) << m;
  m = errors_of_spec(short_gauge);
  EXPECT_NE(m.find("channels.gauge: the profile covers 0 … 1000 m but the output needs 0 … 2000 m"),
            std::string::npos)
      << m;
}

// Issue 16: a cheap mistake anywhere in a run config is reported without generating a long
// random track first (the track is read last, generation skipped once a problem is known), and
// a track whose generation would not fit in memory is refused with the size and the limit.
TEST(ProfileConfig, CheapErrorsBeforeGenerationAndMemoryBound) {
  const std::string base =
      "speed: \"20 m/s\"\nmodel: {type: quarter_car, parameters: {sprung_mass: \"400 kg\", "
      "unsprung_mass: \"40 kg\", suspension_stiffness: \"20 kN/m\", suspension_damping: "
      "\"1.5 kN*s/m\", tyre_stiffness: \"200 kN/m\", tyre_damping: 0, wheel_track: left}}\n"
      "simulation: {duration: \"1 s\"}\n";
  const auto t0 = std::chrono::steady_clock::now();
  try {
    io::parse_run_config(
        base +
            "track:\n  start: \"5 kg\"\n  left: {type: random, spectrum: "
            "fra:4, band: [\"1 m\", \"50 m\"], dx: \"0.1 m\", length: \"100 km\"}\n",
        "cheap.yaml");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("track.start"), std::string::npos) << m;
  }
  // 100 km at 0.1 m would take ~0.1 s to generate; the whole call must be far faster than
  // generating (a loose 5 s bound that still catches a 43 s generation).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  try {
    io::parse_run_config(base +
                             "track:\n  left: {type: random, spectrum: fra:4, band: "
                             "[\"1 m\", \"50 m\"], dx: \"0.01 m\", length: \"1900 km\"}\n",
                         "big.yaml");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("GB of memory to generate"), std::string::npos) << m;
    EXPECT_NE(m.find("the limit is"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace vdsim
