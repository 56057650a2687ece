#include "analysis/weinstock_full_car.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "core/format.hpp"
#include "core/parameter_checks.hpp"

namespace vdsim {

namespace {

constexpr double kFoot = 0.3048;  // m, exact
// The listing's PF = ((2π F)²)/386.: accelerations in g with g = 386 in/s² per inch of v0.
// Kept at 386 (not 386.09) in both variants: it defines the printed unit, it is not a defect.
constexpr double kProgramG = 386.0;

std::string beta_text(double beta) {
  return format_number(beta, 6);
}

}  // namespace

std::vector<ParameterIssue> FullCarProgramParameters::validate() const {
  std::vector<ParameterIssue> out;
  require_positive(out, "speed", speed, "m/s");
  require_positive(out, "truck_centre_distance", truck_centre_distance, "m");
  require_positive(out, "wheel_base", wheel_base, "m");
  // l >= L would put the axles of one truck at or beyond the other truck's centre.
  if (wheel_base > 0.0 && truck_centre_distance > 0.0 && !(wheel_base < truck_centre_distance))
    out.push_back({"wheel_base", "must be smaller than truck_centre_distance (" +
                                     std::to_string(truck_centre_distance) + " m), got " +
                                     std::to_string(wheel_base) + " m"});
  require_positive(out, "mass_ratio", mass_ratio, "dimensionless");
  require_positive(out, "truck_natural_frequency", truck_natural_frequency, "rad/s");
  require_positive(out, "body_natural_frequency", body_natural_frequency, "rad/s");
  require_positive(out, "pitch_inertia_ratio", pitch_inertia_ratio, "dimensionless");
  if (damping_ratios.empty())
    out.push_back({"damping_ratios", "must list at least one damping ratio"});
  for (std::size_t j = 0; j < damping_ratios.size(); ++j) {
    const double b = damping_ratios[j];
    if (!(b >= 0.0) || !std::isfinite(b)) {
      std::ostringstream os;
      os << "must be zero or positive (dimensionless), got " << b;
      out.push_back({"damping_ratios[" + std::to_string(j) + "]", os.str()});
    }
  }
  return out;
}

std::complex<double> full_car_bounce_transfer(const FullCarProgramParameters& p, double beta,
                                              std::complex<double> s) {
  const double w1 = p.truck_natural_frequency, w2 = p.body_natural_frequency, mu = p.mass_ratio;
  // Listing, "COMPUTE Z2/VM": C1 … C5, A1 … A3 (same as C-7/C-8).
  const double C1 = 2.0 * beta / w2;
  const double C2 = w1 * w1 + (2.0 + mu) * w2 * w2;
  const double C3 = (2.0 + mu) * beta;
  const double C4 = 2.0 * w1 * w1 * w2 * w2;
  const double C5 = w2 * w1 * w1;
  const double A1 = C2 / C4, A2 = C3 / C5, A3 = 1.0 / C4;
  // The listing splits DR + jDI by hand for s = jω; the polynomial in s is the same thing.
  return (1.0 + C1 * s) / (1.0 + C1 * s + A1 * s * s + A2 * s * s * s + A3 * s * s * s * s);
}

std::complex<double> full_car_pitch_transfer(const FullCarProgramParameters& p, double beta,
                                             std::complex<double> s, bool as_run) {
  const double w1 = p.truck_natural_frequency, w2 = p.body_natural_frequency, mu = p.mass_ratio;
  const double G = p.pitch_inertia_ratio;
  // Listing, "COMPUTE APHI/V DELTA": X1 … X5, Y1 … Y4. Defect (b): the program (and the text's
  // H2) has X1 = 2Gβ, X4 = (2G² + μ)β. Eliminating y3 from C-9/C-10 with φ = aθ2 gives the
  // numerator 1 + (c2/k2)s = 1 + (2β/ω2)s and the s³ term (2β/ω2)(2G + μ)/(2Gω1²), i.e.
  // X1 = 2β, X4 = (2G + μ)β: the body's damper acts on y3 + aθ2 exactly as in bounce, only the
  // body inertia is m2/G instead of m2.
  const double X1 = as_run ? 2.0 * G * beta : 2.0 * beta;
  const double X2 = w1 * w1 + (2.0 * G + mu) * w2 * w2;
  const double X3 = 2.0 * G * w1 * w1 * w2 * w2;
  const double X4 = as_run ? (2.0 * G * G + mu) * beta : (2.0 * G + mu) * beta;
  const double X5 = G * w2 * w1 * w1;
  const double Y1 = X1 / w2, Y2 = X2 / X3, Y3 = X4 / X5, Y4 = 1.0 / X3;
  return -(1.0 + Y1 * s) / (1.0 + Y1 * s + Y2 * s * s + Y3 * s * s * s + Y4 * s * s * s * s);
}

FullCarWheelBaseFilter full_car_wheel_base_filter(const FullCarProgramParameters& p,
                                                  double frequency_hz, bool as_run) {
  // FB = 2π/LAM, LAM = V/F; FBLL = FB·XLL, FBL = FB·XL (ratios, so SI lengths give the same).
  const double fb = 2.0 * std::numbers::pi * frequency_hz / p.speed;
  const double fbll = fb * p.wheel_base, fbl = fb * p.truck_centre_distance;
  // Defect (a): CFBLL = COS(FBXLL), CFBL = COS(FBXL) with FBXLL, FBXL never assigned; the
  // printed tables reproduce only with them zero, i.e. both cosines 1. The sines use FBLL, FBL.
  const double cfbll = as_run ? 1.0 : std::cos(fbll);
  const double cfbl = as_run ? 1.0 : std::cos(fbl);
  const double sfbll = std::sin(fbll), sfbl = std::sin(fbl);
  // A1, B1, A2, B2 of the listing: real and imaginary parts of 4v̄/v0 and 4v_Δ/v0 (with the true
  // cosines, (1 + e^{jkl})(1 ± e^{jkL}) expanded).
  const double A1 = 1.0 + cfbll + cfbl + cfbll * cfbl - sfbll * sfbl;
  const double B1 = sfbll + sfbl + sfbll * cfbl + cfbll * sfbl;
  const double A2 = 1.0 + cfbll - cfbl - cfbll * cfbl + sfbll * sfbl;
  const double B2 = sfbll - sfbl - sfbll * cfbl - cfbll * sfbl;
  return {std::complex<double>(A1, B1) / 4.0, std::complex<double>(A2, B2) / 4.0};
}

std::vector<ResultTable> full_car_program_response(const FullCarProgramParameters& p, bool as_run,
                                                   const std::vector<double>& frequencies_hz) {
  auto issues = p.validate();
  for (std::size_t i = 0; i < frequencies_hz.size(); ++i) {
    // λ = V/f, so f = 0 has no wavelength; the program's frequency cards start at 0.1 Hz.
    const double f = frequencies_hz[i];
    if (!(f > 0.0) || !std::isfinite(f)) {
      std::ostringstream os;
      os << "must be a positive frequency (Hz), got " << f;
      issues.push_back({"frequencies_hz[" + std::to_string(i) + "]", os.str()});
    }
  }
  throw_if_invalid("weinstock_full_car", issues);

  const std::string variant = as_run ? "as run" : "intended";
  std::vector<ResultTable> tables;
  for (const double beta : p.damping_ratios) {
    ResultTable t;
    t.title = "Weinstock App. C full car, beta = " + beta_text(beta) + " (" + variant + ")";
    t.columns = {"frequency_hz", "zddvo",           "apddvo",           "z2_over_a",
                 "ap_over_a",    "z2_plus_ap_ddvo", "z2_plus_ap_over_a"};
    t.units = {"Hz", "g/in", "g/in", "g*ft/in", "g*ft/in", "g/in", "g*ft/in"};
    t.notes.push_back(
        "Weinstock 1973, Appendix C (full car bounce and pitch), listing of "
        "11/15/69; printed headers FREQ ZDDVO APDDVO Z2/A AP/A and FREQ Z+ADD/V "
        "Z2+AP/A (two tables per beta in the print)");
    t.notes.push_back("variant: " + variant);
    if (as_run) {
      t.notes.push_back(
          "defect (a) reproduced: CFBLL = COS(FBXLL), CFBL = COS(FBXL) with FBXLL, FBXL never "
          "set, so both cosines of the wheel-base filter are 1");
      t.notes.push_back(
          "defect (b) reproduced: pitch transfer function with X1 = 2*G*beta and X4 = "
          "(2*G^2 + mu)*beta as programmed (C-9/C-10 give 2*beta and (2*G + mu)*beta)");
    } else {
      t.notes.push_back(
          "wheel-base filter with the true cosines: vbar/v0 = (1 + e^{jkl})(1 + "
          "e^{jkL})/4, v_delta/v0 = (1 + e^{jkl})(1 - e^{jkL})/4, k = 2*pi*f/V");
      t.notes.push_back(
          "pitch transfer function derived from C-9/C-10: Y1 = 2*beta/w2, Y3 = "
          "(2*G + mu)*beta/(G*w2*w1^2)");
    }
    t.notes.push_back(
        "units as printed: g/in = acceleration in g (386 in/s^2, the listing's "
        "PF = w^2/386) per inch of profile amplitude v0; */A columns times the "
        "wavelength V/f in ft; G = " +
        beta_text(p.pitch_inertia_ratio));
    for (const double f : frequencies_hz) {
      const double omega = 2.0 * std::numbers::pi * f;  // S(I) = 2π F(I)
      const double lambda_ft = p.speed / f / kFoot;     // LAM(I) = V/F(I), ft
      const std::complex<double> s(0.0, omega);
      const auto h1 = full_car_bounce_transfer(p, beta, s);         // Z2VR + jZ2VI
      const auto h2 = full_car_pitch_transfer(p, beta, s, as_run);  // APVR + jAPVI
      const auto filter = full_car_wheel_base_filter(p, f, as_run);
      const double pf = omega * omega / kProgramG;                       // PF(I)
      const double z2ddv = pf * std::abs(filter.bounce) * std::abs(h1);  // PF·Z2VN
      const double apddv = pf * std::abs(filter.pitch) * std::abs(h2);   // PF·APVN
      // ZAR3 + jZAI3 = H1(A1 + jB1) + H2(A2 + jB2); ZAVN = |…|/4.
      const double zaddv = pf * std::abs(h1 * filter.bounce + h2 * filter.pitch);
      t.rows.push_back(
          {f, z2ddv, apddv, z2ddv * lambda_ft, apddv * lambda_ft, zaddv, zaddv * lambda_ft});
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

}  // namespace vdsim
