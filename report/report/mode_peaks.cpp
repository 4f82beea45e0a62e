#include "report/mode_peaks.hpp"

namespace rotor::report {

std::vector<ModePeak> mode_peaks(const std::vector<ResponsePeak>& peaks) {
  const std::vector<double> starts = distinct_peak_speeds(peaks);
  std::vector<ModePeak> modes(starts.size());
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    // The cluster is the last one starting at or below this peak's speed.
    std::size_t k = 0;
    while (k + 1 < starts.size() && starts[k + 1] <= peaks[i].spin_speed) ++k;
    ModePeak& m = modes[k];
    if (!m.members.empty()) {
      const ResponsePeak& best = peaks[m.peak];
      const ResponsePeak& p = peaks[i];
      const bool larger = p.unbounded != best.unbounded ? p.unbounded : p.major > best.major;
      if (larger) m.peak = i;
    } else {
      m.peak = i;
    }
    m.members.push_back(i);
  }
  return modes;
}

}  // namespace rotor::report
