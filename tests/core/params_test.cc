#include "core/params.h"

#include <cmath>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

namespace robosim::core {
namespace {

ParamSet make() {
  return ParamSet({ParamSpec::vector("q0", {0, 2}, "rad,m", "initial q"), ParamSpec::number("m2", 10, "kg", "mass").positive(),
                   ParamSpec::choice("integrator", "rk4", {"rk4", "euler"}, "integrator")});
}

std::string errorOf(ParamSet& p, const std::string& assignment) {
  try {
    p.setAssignment(assignment);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, DefaultsAndOverrides) {
  ParamSet p = make();
  EXPECT_EQ(p.number("m2"), 10);
  p.setAssignment("q0=0.5, -1");
  p.setAssignment("integrator=euler");
  EXPECT_EQ(p.vector("q0")[1], -1);
  EXPECT_EQ(p.text("integrator"), "euler");
  EXPECT_TRUE(p.wasSet("q0"));
  EXPECT_EQ(p.numbers("q0")[0], 0.5);
}

TEST(Params, ErrorsNameTheKeyAndWhatWasExpected) {
  ParamSet p = make();
  EXPECT_NE(errorOf(p, "mass=3").find("unknown parameter 'mass'; valid keys: q0, m2, integrator"), std::string::npos);
  EXPECT_NE(errorOf(p, "m2=abc").find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(errorOf(p, "m2=nan").find("must be finite"), std::string::npos);
  EXPECT_NE(errorOf(p, "m2=inf").find("must be finite"), std::string::npos);
  EXPECT_NE(errorOf(p, "m2=0x10").find("'0x10' is not a number"), std::string::npos) << "decimal notation only";
  EXPECT_NE(errorOf(p, "q0=1,2,3").find("needs 2 numbers"), std::string::npos);
  EXPECT_NE(errorOf(p, "q0=").find("needs 2 numbers"), std::string::npos);
  EXPECT_NE(errorOf(p, "m2=-1").find("must be > 0"), std::string::npos);
  EXPECT_NE(errorOf(p, "integrator=rk5").find("not one of rk4, euler"), std::string::npos);
  EXPECT_NE(errorOf(p, "m2").find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(errorOf(p, "m2=1.5x").find("not a number"), std::string::npos);
  // Out of a double's range: said as such, not as "not a number".
  EXPECT_NE(errorOf(p, "m2=1e-310").find("'1e-310' is too small for a double"), std::string::npos) << errorOf(p, "m2=1e-310");
  EXPECT_NE(errorOf(p, "m2=1e400").find("'1e400' is too large for a double"), std::string::npos) << errorOf(p, "m2=1e400");
  EXPECT_EQ(p.number("m2"), 10) << "a rejected value leaves the old one";
}

TEST(Params, RangesPerAxisValuesAndTypedSetters) {
  ParamSet p({ParamSpec::vector("kp", {25}, "1/s^2", "gain").anySize().positive().atMost(1e6),
              ParamSpec::choice("norm", "23", {"23", "26"}, "norm")});
  p.setAssignment("kp=1,2,3", "--controller-set");
  EXPECT_EQ(p.numbers("kp").size(), 3u) << "a per-axis parameter takes any number of values";
  EXPECT_NE(errorOf(p, "kp=").find("at least 1 number"), std::string::npos) << errorOf(p, "kp=");
  EXPECT_NE(errorOf(p, "kp=2e6").find("must be > 0 and <= 1e+06"), std::string::npos) << errorOf(p, "kp=2e6");
  p.setNumbers("kp", std::vector<double>{4, 16}, "the exercise");
  EXPECT_EQ(p.numbers("kp")[1], 16);
  try {
    p.setNumbers("kp", std::vector<double>{-1}, "the exercise");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("(from the exercise)"), std::string::npos) << e.what();
  }
  try {
    p.setAssignment("nope=1", "--controller-set");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'nope'; valid keys: kp, norm"), std::string::npos) << e.what();
  }
  std::ostringstream listed;
  p.print(listed, true);
  EXPECT_NE(listed.str().find("4,16"), std::string::npos) << "values in effect:\n" << listed.str();
  EXPECT_NE(listed.str().find("[> 0 and <= 1e+06]"), std::string::npos) << listed.str();
}

}  // namespace
}  // namespace robosim::core

namespace robosim::core {
namespace {

// A declaration from outside (a plug-in's, a Python controller's) is checked (issue 36, item 15): a key
// --set could not give, or a default that is not finite, is named.
TEST(ParamSpecs, AKeyThatIsNoNameOrADefaultThatIsNotFiniteIsAProblem) {
  EXPECT_EQ(specProblem(ParamSpec::number("kp_1", 2, "N/m", "")), "");
  for (const std::string& key : std::vector<std::string>{"", "a b", "kp=1", "k\nx", "1kp", std::string(65, 'k')}) {
    EXPECT_NE(specProblem(ParamSpec::number(key, 2, "", "")).find("is not a name"), std::string::npos) << key;
  }
  EXPECT_NE(specProblem(ParamSpec::number("kp", std::nan(""), "", "")).find("parameter 'kp' has a default that is not finite"),
            std::string::npos);
  EXPECT_NE(specProblem(ParamSpec::vector("kd", {1, HUGE_VAL}, "", "")).find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace robosim::core
