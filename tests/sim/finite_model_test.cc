// A model with a NaN or an infinity in it is refused at load, naming the element, MJCF and URDF
// alike: MuJoCo 2.2 reads a NaN as the attribute's default (with a warning) and takes an infinity as
// it is. Every model robosim ships is finite.
#include "sim/finite_model.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/model_loader.h"

namespace robosim::sim {
namespace {

std::string refusal(const std::string& body_xml, const std::string& option = "") {
  try {
    loadModelFromString("<mujoco>" + option + "<worldbody>" + body_xml + "</worldbody></mujoco>", "nan_model.xml");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(FiniteModel, ANonFiniteNumberIsRefusedNamingTheElement) {
  const std::string joint = "<joint name='j' type='hinge'/>";
  const struct {
    std::string body, option, message;
  } cases[] = {
      {"<body name='arm' pos='nan 0 0'>" + joint + "<geom name='g' size='0.1' mass='1'/></body>", "",
       "<body name=\"arm\">, pos=\"nan 0 0\" (line 1) holds a NaN, which MuJoCo would replace by the attribute's default"},
      {"<body name='arm'>" + joint + "<geom name='g' size='0.1' mass='NaN'/></body>", "", "<geom name=\"g\">, mass=\"NaN\" (line 1)"},
      {"<body name='arm'>" + joint + "<geom name='g' size='inf' mass='1'/></body>", "", "body 'arm' has a non-finite body_inertia[0] (inf)"},
      {"<body name='arm' pos='0 -inf 0'>" + joint + "<geom name='g' size='0.1' mass='1'/></body>", "",
       "body 'arm' has a non-finite body_pos[1] (-inf)"},
      {"<body name='arm'><joint name='j' type='hinge' damping='inf'/><geom name='g' size='0.1' mass='1'/></body>", "",
       "joint 'j' has a non-finite dof_damping[0] (inf)"},
      {"<body name='arm'>" + joint + "<geom name='g' size='0.1' mass='1'/></body>", "<option gravity='0 0 -inf'/>",
       "has a non-finite option gravity[2] (-inf)"},
  };
  for (const auto& c : cases) {
    const std::string message = refusal(c.body, c.option);
    EXPECT_NE(message.find("model 'nan_model.xml': "), std::string::npos) << message;
    EXPECT_NE(message.find(c.message), std::string::npos) << c.body << c.option << "\n" << message;
  }
  // The same model with finite numbers loads.
  EXPECT_EQ(refusal("<body name='arm'>" + joint + "<geom name='g' size='0.1' mass='1'/></body>"), "(loaded)");
}

TEST(FiniteModel, AUrdfWithANaNIsRefusedToo) {
  const std::string path = ::testing::TempDir() + "/robosim_nan.urdf";
  std::ofstream(path) << "<robot name='r'><link name='base'/><link name='arm'><inertial><origin xyz='0 0 0'/><mass value='nan'/>"
                         "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
                         "<joint name='j' type='continuous'><parent link='base'/><child link='arm'/><origin xyz='0 0 0'/>"
                         "<axis xyz='0 0 1'/></joint></robot>";
  try {
    loadModel(path);
    FAIL() << "a URDF with mass nan loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("<mass>, value=\"nan\" (line 1) holds a NaN"), std::string::npos) << e.what();
  }
}

TEST(FiniteModel, EveryShippedModelIsFinite) {
  for (const auto& e : std::filesystem::directory_iterator(std::string(ROBOSIM_SOURCE_DIR) + "/models")) {
    const std::string ext = e.path().extension().string();
    if (ext != ".xml" && ext != ".urdf") continue;
    EXPECT_NO_THROW(requireFiniteModel(loadModel(e.path().string()).get(), e.path().string())) << e.path();
  }
}

}  // namespace
}  // namespace robosim::sim
