#pragma once
// The standard figures of one case, as `rotor plot` writes them and the design report shows
// them: schematic, Bode plot at every station, orbits at every response peak, mode shapes of the
// critical speeds, Campbell diagram.
#include <string>
#include <vector>

#include "figures/figure_file.hpp"
#include "rotor/analysis/critical_speeds.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/case_file.hpp"

namespace rotor::figures {

struct StandardFigure {
  enum class Kind { kSchematic, kResponse, kOrbits, kModeShapes, kCampbell };
  Kind kind = Kind::kSchematic;
  FigureFile file;
  std::string caption;  // plain text
};

// Distinct response peak speeds of `results` [rad/s], ascending: peaks at different stations
// within 1 % of each other are one peak (the same mode seen from several stations).
std::vector<double> distinct_peak_speeds(const CaseResults& results);

// The undamped critical speeds the case's figures and design report show: those the case asks
// for in [critical_speeds] (results.critical_speeds, the same numbers as summary.json); without
// that table every one below 1.25 times the top of the sweep (at most 8), or the first 4 without
// a sweep. Empty for a one-mass case.
CriticalSpeeds case_critical_speeds(const Case& c, const CaseResults& results);

// At most this many Bode figures per case (README "Limits"): a rotor of 1001 stations would
// otherwise draw 1001 of them.
inline constexpr std::size_t kMaxBodeFigures = 20;

// The stations (user nodes, 0-based, ascending) that get a Bode figure: every station of
// c.stations when there are at most kMaxBodeFigures; otherwise the stations at a bearing or a
// disk (every station when none is), thinned to kMaxBodeFigures evenly spread over them, first
// and last kept.
std::vector<std::size_t> bode_stations(const Case& c);

std::vector<StandardFigure> standard_figures(const Case& c,
                                             const CaseResults& results,
                                             const CriticalSpeeds& critical);

}  // namespace rotor::figures
