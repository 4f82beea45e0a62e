#pragma once
#include <cstddef>
#include <vector>

#include "rotor/analysis/response_peaks.hpp"
#include "rotor/analysis/unbalance_response.hpp"
#include "rotor/model/rotor.hpp"
#include "rotor/numerics/fe_assembly.hpp"

namespace rotor {

// The finite element formulation solves the same system, assembled by FeAssembler,
//   (K + i Omega C(Omega) - Omega^2 M + i Omega (Omega G)) q = F(Omega),
// with the same solver: UnbalanceResponseSolver(std::make_shared<FeAssembler>(rotor, options)).

// The finite element unbalance response over `spin_speeds` [rad/s] at every user node: the same
// plain data as unbalance_response() (so response.csv, peaks and ellipses are written by the same
// code), speeds run on all cores with results identical to a one-thread run.
UnbalanceResponse fe_unbalance_response(const Rotor& rotor,
                                        const FeOptions& options,
                                        const std::vector<double>& spin_speeds);

// Refined response peaks of the finite element model (response_peaks() on its solver).
std::vector<ResponsePeak> fe_response_peaks(const Rotor& rotor,
                                            const FeOptions& options,
                                            const UnbalanceResponse& response,
                                            std::size_t node,
                                            double relative_tolerance = 1e-10);

}  // namespace rotor
