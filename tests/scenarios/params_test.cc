#include "scenarios/params.h"

#include <fstream>

#include <gtest/gtest.h>

namespace robosim::scenarios {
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
  EXPECT_EQ(p.toJson()["q0"][0], 0.5);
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

TEST(Params, YamlConfig) {
  const std::string path = ::testing::TempDir() + "/cfg.yaml";
  std::ofstream(path) << "q0: [0.1, 3]\nm2: 4.5\nintegrator: euler\n";
  ParamSet p = make();
  p.loadYaml(path);
  EXPECT_EQ(p.vector("q0")[1], 3);
  EXPECT_EQ(p.number("m2"), 4.5);
  std::ofstream(path) << "m3: 1\n";
  try {
    make().loadYaml(path);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'm3'"), std::string::npos);
  }
  std::ofstream(path) << "q0: [1, 2\n";
  EXPECT_THROW(make().loadYaml(path), ParamError);
  EXPECT_THROW(make().loadYaml(path + ".missing"), ParamError);
}

std::string yamlError(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/robosim_params.yaml";
  std::ofstream(path) << text;
  ParamSet p = make();
  try {
    p.loadYaml(path);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, YamlDuplicatesDocumentsAndFolders) {
  EXPECT_NE(yamlError("m2: 3\nm2: 4\n").find("key 'm2' appears twice"), std::string::npos);
  EXPECT_NE(yamlError("m2: 3\n---\nm2: 4\n").find("2 YAML documents"), std::string::npos);
  EXPECT_EQ(yamlError("m2: 3\nq0: [1, 2]\n"), "");
  ParamSet p = make();
  try {
    p.loadYaml(::testing::TempDir());
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace robosim::scenarios
