// Parameter paths of rotor study (study/parameter_path.hpp): a value reached by index, by name
// and by a quoted name is the one replaced, integers stay integers, and a path the case cannot
// hold is an error naming it.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "rotor/io/toml_reader.hpp"
#include "rotor/study/apply_parameter.hpp"
#include "rotor/study/parameter_path.hpp"

namespace rotor::study {
namespace {

const char* kCase = R"([sweep]
from = 1000
step = 50
[[bearing]]
name = "left bearing"
kxx = 1.0
[[bearing]]
name = "right"
kxx = 2.0
)";

std::string set(const std::string& path, double value) {
  toml::table root = parse_toml({"case.toml", kCase});
  apply_parameter(root, parse_parameter_path(path, {"s.toml", 1, 1}), value, {"s.toml", 1, 1});
  std::ostringstream out;
  out << toml::toml_formatter(root);
  return out.str();
}

std::string error(const std::string& path) {
  try {
    set(path, 3.0);
  } catch (const InputError& e) {
    return e.message();
  }
  return "";
}

TEST(ParameterPath, ReachesAValueByIndexNameOrQuotedName) {
  EXPECT_NE(set("bearing[2].kxx", 7.5).find("kxx = 7.5"), std::string::npos);
  const std::string by_name = set("bearing.right.kxx", 7.5);
  EXPECT_EQ(by_name, set("bearing[2].kxx", 7.5));
  EXPECT_EQ(set("bearing.\"left bearing\".kxx", 7.5), set("bearing[1].kxx", 7.5));
  EXPECT_NE(set("bearing[1].kxx", 7.5), set("bearing[2].kxx", 7.5));
  EXPECT_NE(set("bearing[1].cxx", 4.0).find("cxx = 4.0"), std::string::npos);  // a new key
  EXPECT_NE(set("sweep.step", 13.0).find("step = 13\n"), std::string::npos);   // integer kept
  EXPECT_NE(set("sweep.step", 12.5).find("step = 12.5"), std::string::npos);
}

TEST(ParameterPath, APathTheCaseCannotHoldIsAnError) {
  EXPECT_EQ(error("disk[1].mass"), "parameter path 'disk[1].mass': the case has no 'disk'");
  EXPECT_EQ(error("bearing[3].kxx"),
            "parameter path 'bearing[3].kxx': the case has 2 'bearing' tables, not 3");
  EXPECT_EQ(error("bearing.middle.kxx"),
            "parameter path 'bearing.middle.kxx': no 'bearing' table is named 'middle'");
  EXPECT_EQ(error("bearing[1].name"),
            "parameter path 'bearing[1].name': 'bearing[1].name' is not a number in the case");
  EXPECT_EQ(error("sweep[1].step"),
            "parameter path 'sweep[1].step': 'sweep' is not an array of tables");
  EXPECT_EQ(error("bearing[0].kxx"), "parameter path 'bearing[0].kxx': indices count from 1");
  EXPECT_EQ(error("sweep"), "parameter path 'sweep': 'sweep' is not a number in the case");
}

}  // namespace
}  // namespace rotor::study
