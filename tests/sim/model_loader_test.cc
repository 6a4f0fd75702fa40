#include "sim/model_loader.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

namespace robosim::sim {
namespace {

TEST(ModelLoader, LoadsMjcfAndUrdf) {
  EXPECT_EQ(loadModel("models/rp_planar.xml")->nv, 2);
  EXPECT_EQ(loadModel("models/rp_planar.urdf")->nv, 2);
}

TEST(ModelLoader, MissingFileNamesThePath) {
  try {
    loadModel("models/does_not_exist.xml");
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("models/does_not_exist.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(ModelLoader, MalformedXmlCarriesMujocosMessageWithTheLine) {
  const std::string path = ::testing::TempDir() + "/broken.xml";
  std::ofstream(path) << "<mujoco>\n  <worldbody>\n    <body>\n  </worldbody>\n</mujoco>\n";
  try {
    loadModel(path);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("Line number=3"), std::string::npos) << msg;
  }
}

TEST(ModelLoader, SemanticErrorIsReadable) {
  try {
    loadModelFromString("<mujoco><worldbody><body><joint type=\"hinge\"/><geom size=\"-1\"/></body></worldbody></mujoco>");
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("model.xml"), std::string::npos) << e.what();
  }
}

TEST(ModelLoader, MalformedUrdfIsAnError) {
  const std::string path = ::testing::TempDir() + "/broken.urdf";
  std::ofstream(path) << "<robot name=\"r\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
                         "<child link=\"missing\"/></joint></robot>";
  EXPECT_THROW(loadModel(path), ModelError);
}

TEST(ModelLoader, LoadsFromString) {
  auto m = loadModelFromString(
      "<mujoco><worldbody><body><joint type=\"slide\"/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  EXPECT_EQ(m->nq, 1);
}

}  // namespace
}  // namespace robosim::sim
