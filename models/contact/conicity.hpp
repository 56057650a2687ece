// Equivalent conicity tan γe of a rolling-radius-difference function Δr(y) (EN 15302), two ways:
//
// 1. Harmonic linearisation (the describing function; EN 15302's "equivalent linearisation"):
//    for the harmonic motion y = ŷ sin θ, the first Fourier coefficient of Δr,
//      tan γe(ŷ) = (1/(2ŷ)) (1/π) ∫₀^{2π} Δr(ŷ sin θ) sin θ dθ,
//    i.e. the slope of the straight line 2 tan γe · y that best fits Δr over one cycle of the
//    motion (least squares in time). Computed by the trapezoidal rule on 4096 points of θ
//    (spectrally accurate for smooth Δr; for a kinked Δr the error is O(ŷ⁻¹ Δθ²) of the kink).
//
// 2. Kinematic wheelset (Klingel) in the distance domain: with dy/ds = ψ and
//    dψ/ds = −Δr(y)/(2 l r0) (the yaw that the radius difference steers, for contact points
//    2l apart and the centred rolling radius r0), started at y = ŷ, ψ = 0, the period Λ of the
//    free oscillation gives tan γe = 4π² l r0 / Λ² (Klingel's Λ = 2π √(l r0 / tan γ) read
//    backwards). Integrated with RK4 (4000 steps per linear wavelength), the period from the
//    second zero of ψ interpolated between steps.
//
// For Δr = 2αy both give α exactly. They differ for a nonlinear Δr: method 1 weights Δr by the
// time the motion spends at each y (an average of Δr/y), method 2 by the potential it stores
// (the period is an integral of 1/√(V(ŷ) − V(y))), so a stiffening Δr near ŷ (flange) raises
// method 1 more; and method 2 follows an asymmetric Δr's own negative half-cycle.
//
// Δr is given as samples (y increasing) joined linearly; amplitudes beyond the samples throw
// vdsim::Error.
#pragma once

#include <vector>

namespace vdsim::contact {

double equivalent_conicity_harmonic(const std::vector<double>& y, const std::vector<double>& dr,
                                    double amplitude);

double equivalent_conicity_kinematic(const std::vector<double>& y, const std::vector<double>& dr,
                                     double amplitude, double contact_half_distance,
                                     double rolling_radius);

}  // namespace vdsim::contact
