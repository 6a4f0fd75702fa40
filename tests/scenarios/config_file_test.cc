// --config files: exercise parameters, and the controller section (--controller and
// --controller-set in a file).
#include "scenarios/config_file.h"

#include <fstream>

#include <gtest/gtest.h>

namespace robosim::scenarios {
namespace {

ParamSet make() {
  return ParamSet({ParamSpec::vector("q0", {0, 2}, "rad,m", "initial q"), ParamSpec::number("m2", 10, "kg", "mass").positive(),
                   ParamSpec::choice("integrator", "rk4", {"rk4", "euler"}, "integrator")});
}

TEST(ConfigFile, YamlConfig) {
  const std::string path = ::testing::TempDir() + "/cfg.yaml";
  std::ofstream(path) << "q0: [0.1, 3]\nm2: 4.5\nintegrator: euler\n";
  ParamSet p = make();
  readConfigFile(path).applyTo(p);
  EXPECT_EQ(p.vector("q0")[1], 3);
  EXPECT_EQ(p.number("m2"), 4.5);
  std::ofstream(path) << "m3: 1\n";
  try {
    ParamSet q = make();
    readConfigFile(path).applyTo(q);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'm3'"), std::string::npos);
  }
  std::ofstream(path) << "q0: [1, 2\n";
  EXPECT_THROW(readConfigFile(path), ParamError);
  EXPECT_THROW(readConfigFile(path + ".missing"), ParamError);
}

// --controller-config: one mapping of the controller's own pairs; a `controller:` section is refused.
TEST(ConfigFile, ControllerConfigIsTheControllersPairsOnly) {
  const std::string path = ::testing::TempDir() + "/robosim_controller.yaml";
  std::ofstream(path) << "kp: [4, 16]\nkd: 8\n";
  const auto pairs = readControllerConfigFile(path);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(std::string("kp"), std::string("4,16")));
  EXPECT_EQ(pairs[1], std::make_pair(std::string("kd"), std::string("8")));
  std::ofstream(path) << "controller: pid\n";
  try {
    readControllerConfigFile(path);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("holds a 'controller' section"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readControllerConfigFile(path + ".missing"), ParamError);
}

std::string yamlError(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/robosim_params.yaml";
  std::ofstream(path) << text;
  ParamSet p = make();
  try {
    readConfigFile(path).applyTo(p);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigFile, YamlDuplicatesDocumentsAndFolders) {
  EXPECT_NE(yamlError("m2: 3\nm2: 4\n").find("key 'm2' appears twice"), std::string::npos);
  EXPECT_NE(yamlError("m2: 3\n---\nm2: 4\n").find("2 YAML documents"), std::string::npos);
  EXPECT_EQ(yamlError("m2: 3\nq0: [1, 2]\n"), "");
  ParamSet p = make();
  try {
    readConfigFile(::testing::TempDir());
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("a folder, not a regular file"), std::string::npos) << e.what();
  }
}

// What the YAML parser would misreport or recurse on is said plainly (issue 17's inputs).
TEST(ConfigFile, DeepNestingBinaryBytesAndYamlInfinityAreSaidPlainly) {
  EXPECT_NE(yamlError("m2: " + std::string(100000, '[') + std::string(100000, ']') + "\n").find("too deeply nested"),
            std::string::npos);
  EXPECT_NE(yamlError(std::string("m2: 3\0\n", 7)).find("is not a text file (it holds a NUL byte)"), std::string::npos);
  EXPECT_NE(yamlError("m2: .inf\n").find("value must be finite"), std::string::npos);
  EXPECT_NE(yamlError("q0: [-.Inf, 1]\n").find("value must be finite"), std::string::npos);
  EXPECT_EQ(yamlError("q0: [[1], 2]\n").find("too deeply"), std::string::npos) << "two levels are a parameter file's";
  // Block style nests too (yaml-cpp said "bad file" at ~500 levels); a "[" inside a quoted value is
  // text, not nesting; a "\0" escape is named, not a message cut short (issue 36, item 14).
  std::string deep;
  for (int i = 0; i < 600; ++i) deep += std::string(i, ' ') + "k" + std::to_string(i) + ":\n";
  EXPECT_NE(yamlError(deep + std::string(600, ' ') + "x: 1\n").find("is too deeply nested (601 levels"), std::string::npos);
  const std::string quoted = yamlError("integrator: \"" + std::string(40, '[') + "\"\n");
  EXPECT_EQ(quoted.find("too deeply"), std::string::npos) << quoted;
  EXPECT_NE(quoted.find("is not one of rk4, euler"), std::string::npos) << quoted;
  EXPECT_NE(yamlError("integrator: \"eu\\0ler\"\n").find("'integrator' holds a NUL character (a \\0 escape)"), std::string::npos);
}

TEST(ConfigFile, TheControllerSectionNamesAControllerAndItsParameters) {
  const std::string path = ::testing::TempDir() + "/robosim_controller.yaml";
  std::ofstream(path) << "m2: 3\ncontroller:\n  name: computed_torque\n  kp: [4, 16]\n  kd: 8\n";
  const ConfigFile c = readConfigFile(path);
  EXPECT_EQ(c.controller, "computed_torque");
  ASSERT_EQ(c.controller_params.size(), 2u);
  EXPECT_EQ(c.controller_params[0].first, "kp");
  EXPECT_EQ(c.controller_params[0].second, "4,16");
  ParamSet p = make();
  c.applyTo(p);
  EXPECT_EQ(p.number("m2"), 3) << "the exercise's keys go to the exercise";
  std::ofstream(path) << "controller: pid\n";
  EXPECT_EQ(readConfigFile(path).controller, "pid");
  std::ofstream(path) << "controller: [1, 2]\n";
  EXPECT_THROW(readConfigFile(path), ParamError);
  std::ofstream(path) << "controller:\n  kp: 1\n  kp: 2\n";
  EXPECT_THROW(readConfigFile(path), ParamError) << "a duplicate key in the section";
}

}  // namespace
}  // namespace robosim::scenarios
