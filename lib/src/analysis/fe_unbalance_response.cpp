#include "rotor/analysis/fe_unbalance_response.hpp"

#include <memory>

namespace rotor {

UnbalanceResponse fe_unbalance_response(const Rotor& rotor,
                                        const FeOptions& options,
                                        const std::vector<double>& spin_speeds) {
  return unbalance_response(std::make_shared<FeAssembler>(rotor, options), spin_speeds);
}

std::vector<ResponsePeak> fe_response_peaks(const Rotor& rotor,
                                            const FeOptions& options,
                                            const UnbalanceResponse& response,
                                            std::size_t node,
                                            double relative_tolerance) {
  UnbalanceResponseSolver solver(std::make_shared<FeAssembler>(rotor, options));
  return response_peaks(solver, response, node, relative_tolerance);
}

}  // namespace rotor
