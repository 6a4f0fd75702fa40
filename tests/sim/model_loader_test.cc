#include "sim/model_loader.h"

#include <cstdio>
#include <cstring>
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

// A second load of an unchanged file is the model compiled the first time, bit for bit; a file
// rewritten in between (at once: the same size, within one clock tick) is compiled again.
TEST(ModelLoader, ALoadedFileIsCompiledOnceUntilItsTextChanges) {
  const std::string path = ::testing::TempDir() + "/cached.xml";
  const auto write = [&](const char* mass) {
    std::ofstream(path) << "<mujoco><worldbody><body><joint type=\"slide\"/><geom size=\"0.1\" mass=\"" << mass
                        << "\"/></body></worldbody></mujoco>";
  };
  write("2");
  auto a = loadModel(path), b = loadModel(path);
  ASSERT_NE(a.get(), b.get()) << "each load is a model of its own";
  EXPECT_EQ(a->nbody, b->nbody);
  EXPECT_EQ(a->body_mass[1], 2);
  EXPECT_EQ(b->body_mass[1], 2);
  a->body_mass[1] = 7;  // a caller's change stays in its copy
  EXPECT_EQ(loadModel(path)->body_mass[1], 2);
  write("3");
  EXPECT_EQ(loadModel(path)->body_mass[1], 3);
  // The scenarios' models: a cached copy equals a fresh compile in every number MuJoCo keeps.
  auto fresh = loadModel("models/planar3r_vertical.xml"), copy = loadModel("models/planar3r_vertical.xml");
  ASSERT_EQ(fresh->nbuffer, copy->nbuffer);
  EXPECT_EQ(std::memcmp(fresh->buffer, copy->buffer, static_cast<size_t>(fresh->nbuffer)), 0);
  EXPECT_EQ(std::memcmp(&fresh->opt, &copy->opt, sizeof(mjOption)), 0);
}

}  // namespace
}  // namespace robosim::sim
