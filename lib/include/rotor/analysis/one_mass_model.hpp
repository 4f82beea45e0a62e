#pragma once
#include <complex>
#include <cstddef>
#include <vector>

#include "rotor/analysis/response_peaks.hpp"
#include "rotor/analysis/unbalance_response.hpp"
#include "rotor/model/one_mass.hpp"

namespace rotor {

// Complex x amplitudes at the mass (X1) and at the bearings (X2) [m] at spin speed Omega
// [rad/s]: x(t) = Re(X e^{i Omega t}), y = Re(-i X e^{i Omega t}) (a forward circle of radius
// |X|). From appendix C's equations (C1)*-(C4)*,
//   -M Omega^2 X1 + 2 Ks (X1 - X2) = M a Omega^2,   Ks (X1 - X2) = (K + i Omega D) X2,
// so with r = Omega / omega_s, omega_s^2 = 2 Ks / M, k = K / Ks and eta = Omega D / Ks:
//   X1 = a r^2 (1 + k + i eta) / ((1 - r^2)(1 + k + i eta) - 1),   X2 = X1 / (1 + k + i eta),
// whose magnitudes are appendix C's (C6) and (C7):
//   |X1| = a r^2 sqrt((1 + k)^2 + eta^2) / sqrt((k - r^2 (1 + k))^2 + eta^2 (1 - r^2)^2),
//   |X2| = a r^2 / sqrt((k - r^2 (1 + k))^2 + eta^2 (1 - r^2)^2).
struct OneMassAmplitudes {
  SolveStatus status = SolveStatus::kOk;  // kSingular at the undamped resonance itself
  std::complex<double> mass = 0.0;        // X1 [m]
  std::complex<double> bearing = 0.0;     // X2 [m]
};

OneMassAmplitudes one_mass_amplitudes(const OneMassModel& model, double spin_speed);

// User nodes of the one-mass model's response: 0 = the mass, 1 = the bearings.
inline constexpr std::size_t kOneMassNode = 0;
inline constexpr std::size_t kOneMassBearingNode = 1;

// The one-mass unbalance response over `spin_speeds` [rad/s], as the same plain data as the
// distributed models (node_count 2: kOneMassNode, kOneMassBearingNode), so that response.csv and
// the peaks are written by the same code.
UnbalanceResponse one_mass_response(const OneMassModel& model,
                                    const std::vector<double>& spin_speeds);

// Refined response peaks of the one-mass model at `node` (response_peaks() on the closed form).
std::vector<ResponsePeak> one_mass_peaks(const OneMassModel& model,
                                         const UnbalanceResponse& response,
                                         std::size_t node,
                                         double relative_tolerance = 1e-10);

}  // namespace rotor
