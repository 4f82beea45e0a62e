// `rotor new --units SI|US`: a commented starter case on stdout, one per unit system. Both are
// run by tests/cli_commands_test.cpp through `rotor check` and `rotor run`, so they stay valid.
#include <fmt/format.h>

#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace rotor::cli {
namespace {

// A 1.2 m x 60 mm steel shaft with a disk at midspan on two isotropic bearings (illustrative
// data, chosen so that the first critical speed lies inside the sweep).
constexpr const char* kStarterSi =
    R"(# A starter case written by `rotor new --units SI`: a 1.2 m x 60 mm steel shaft with one disk
# at midspan on two isotropic bearings (illustrative data). Every key is described in
# docs/case-file.md (installed: /usr/share/doc/rotor/docs/case-file.md).
#   rotor check starter.toml    validate, solve nothing
#   rotor run starter.toml      response.csv, summary.json in out/starter/
#   rotor report starter.toml   design report: out/starter/report.html
[case]
name = "starter"    # the output folder, OUT/starter/
title = "Starter rotor: one disk between two bearings"
units = "SI"        # m, kg, N, N*s/m, unbalance kg*m; speeds always rpm

[[material]]
name = "steel"
E = 211e9           # Young's modulus [Pa]
density = 7810      # [kg/m^3]

# The shaft from left to right; node i is at the left end of section i (nodes 1 ... 3).
[[section]]
length = 0.6        # [m]
od = 0.06           # outer diameter [m]; id = bore (default 0)
elements = 4        # how densely shapes are sampled; the exact method is exact at any length

[[section]]
length = 0.6
od = 0.06
elements = 4

# A disk from its geometry: mass and inertias follow from the material.
[[disk]]
node = 2
name = "disk"
od = 0.35           # [m]
id = 0.06           # bore [m]
width = 0.05        # axial width [m]

[[bearing]]
node = 1
name = "left bearing"
k = 2e7             # stiffness [N/m], kxx = kyy (or kxx, kxy, kyx, kyy)
c = 2e3             # damping [N*s/m], cxx = cyy (or cxx, cxy, cyx, cyy)

[[bearing]]
node = 3
name = "right bearing"
k = 2e7
c = 2e3

[[unbalance]]
node = 2
amount = 1e-4       # [kg*m] (or { value = 100, unit = "g*mm" }, or "api")
phase = 0           # degrees from +x toward +y

# Unbalance response speeds [rpm].
[sweep]
from = 500
to = 12000
points = 231

# The undamped critical speeds (Wittrick-Williams: none is missed).
[critical_speeds]
count = 3

# The operating range the design report checks separation margins against [rpm].
[operating]
from = 4000
to = 6000
)";

// The same rotor in US units (in, lbf, lbf*s/in, oz*in), rounded to US sizes.
constexpr const char* kStarterUs =
    R"(# A starter case written by `rotor new --units US`: a 48 in x 2.4 in steel shaft with one disk
# at midspan on two isotropic bearings (illustrative data). Every key is described in
# docs/case-file.md (installed: /usr/share/doc/rotor/docs/case-file.md).
#   rotor check starter.toml    validate, solve nothing
#   rotor run starter.toml      response.csv, summary.json in out/starter/
#   rotor report starter.toml   design report: out/starter/report.html
[case]
name = "starter"    # the output folder, OUT/starter/
title = "Starter rotor: one disk between two bearings"
units = "US"        # in, lbf, lbf*s/in, unbalance oz*in; speeds always rpm

[[material]]
name = "steel"
E = 30e6            # Young's modulus [psi]
weight_density = 0.283  # [lbf/in^3] (or density, in lbf*s^2/in^4)

# The shaft from left to right; node i is at the left end of section i (nodes 1 ... 3).
[[section]]
length = 24.0       # [in]
od = 2.4            # outer diameter [in]; id = bore (default 0)
elements = 4        # how densely shapes are sampled; the exact method is exact at any length

[[section]]
length = 24.0
od = 2.4
elements = 4

# A disk from its geometry: mass and inertias follow from the material.
[[disk]]
node = 2
name = "disk"
od = 14.0           # [in]
id = 2.4            # bore [in]
width = 2.0         # axial width [in]

[[bearing]]
node = 1
name = "left bearing"
k = 1.1e5           # stiffness [lbf/in], kxx = kyy (or kxx, kxy, kyx, kyy)
c = 11.0            # damping [lbf*s/in], cxx = cyy (or cxx, cxy, cyx, cyy)

[[bearing]]
node = 3
name = "right bearing"
k = 1.1e5
c = 11.0

[[unbalance]]
node = 2
amount = 0.1        # [oz*in] (or { value = 100, unit = "g*mm" }, or "api")
phase = 0           # degrees from +x toward +y

# Unbalance response speeds [rpm].
[sweep]
from = 500
to = 12000
points = 231

# The undamped critical speeds (Wittrick-Williams: none is missed).
[critical_speeds]
count = 3

# The operating range the design report checks separation margins against [rpm].
[operating]
from = 4000
to = 6000
)";

struct NewOptions {
  std::string units = "SI";
};

}  // namespace

void add_new_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<NewOptions>();
  CLI::App* command = app.add_subcommand(
      "new",
      "Print a commented starter case (TOML) on stdout: a shaft with a disk on two bearings, "
      "with a sweep, critical speeds and an operating range. `rotor new > my.toml`.");
  command->add_option("--units", options->units, "Unit system of the case: SI (default) or US")
      ->check(CLI::IsMember({"SI", "US"}));
  command->callback([options, &action] {
    action = [options] {
      fmt::print("{}", options->units == "US" ? kStarterUs : kStarterSi);
      return static_cast<int>(kSuccess);
    };
  });
}

}  // namespace rotor::cli
