// The robosim-new templates, made and built against the installed robosim by the fixture
// (tests/outside/outside_build.sh): the controller template runs on two exercises and is graded as
// another law, the scenario template is an exercise of its own with the standard command line.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/outside/outside.h"
#include "tests/support/run_binary.h"

namespace robosim::outside_test {
namespace {

namespace fs = std::filesystem;

TEST(ControllerTemplate, RunsOnTheMassPulleyAndPassesWhatItAchieves) {
  const std::string dir = test::freshDir(test::testName());
  // Not --quiet: what the terminal says is part of the test.
  const auto r = runInstalled("mass_pulley_pid --controller " + templatePlugin() + " --check --render none --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = test::readSummary(dir);
  EXPECT_EQ(s["controller"], "my_controller");
  EXPECT_EQ(s["plugin"]["graded_as"], "another law");
  ASSERT_FALSE(test::findCheck(s, "theta_reaches_theta_d").is_null());
  EXPECT_TRUE(test::findCheck(s, "theta_reaches_theta_d")["pass"].get<bool>());
  // The exercise's PID closed-form checks (its gains) do not describe another law: not applicable,
  // and the run says how many and how to be graded as the PID.
  EXPECT_TRUE(test::findCheck(s, "poles").value("skipped", false));
  const std::string said = "7 checks of the exercise's own law do not apply; declare implements = \"pid\" to be graded as it";
  bool noted = false;
  for (const auto& n : s["notes"]) noted |= n.get<std::string>() == said;
  EXPECT_TRUE(noted) << s["notes"].dump();
  EXPECT_NE(r.output.find(said), std::string::npos) << "the terminal says it too:\n" << r.output;
  // Its signal, logged with its unit.
  EXPECT_FALSE(test::readCsvColumns(dir + "/log.csv", {"e_theta"})[0].empty());
  EXPECT_EQ(s["units"]["e_theta"], "m");
}

TEST(ControllerTemplate, RunsOnThePolar2rWhereItCannotTrack) {
  // A PID follows a moving reference with a lag, and knows no payload: the tracking check fails.
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("polar2r_adaptive --controller " + templatePlugin() + " --check --quiet --render none --out " + dir);
  ASSERT_EQ(r.code, 1) << r.output;
  const auto s = test::readSummary(dir);
  EXPECT_EQ(s["status"], "checks_failed");
  ASSERT_FALSE(test::findCheck(s, "tracking_converges").is_null());
  EXPECT_FALSE(test::findCheck(s, "tracking_converges")["pass"].get<bool>());
}

TEST(ScenarioTemplate, IsAnExerciseWithTheStandardCommandLineAndAPassingCheck) {
  const std::string exe = outsideDir() + "/my_exercise/my_exercise";
  const std::string dir = test::freshDir(test::testName());
  const auto r = test::runCommand("cd '" + outsideDir() + "/work' && '" + exe + "' --check --quiet --render png --width 160 --height 120 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = test::readSummary(dir);
  EXPECT_EQ(s["scenario"], "my_exercise");
  ASSERT_FALSE(test::findCheck(s, "theta_end").is_null());
  EXPECT_TRUE(test::findCheck(s, "theta_end")["pass"].get<bool>());
  // The installed model, not the source tree's.
  EXPECT_EQ(s["model_file"], fs::canonical(outsideDir() + "/prefix/share/robosim/models/mass_pulley_rigid.xml").string());
  EXPECT_TRUE(fs::exists(dir + "/report.html"));
  EXPECT_TRUE(fs::exists(dir + "/plots/theta.png"));
  // The standard command line: --help, --set, and bad input exit 2.
  EXPECT_EQ(test::runCommand("'" + exe + "' --help").code, 0);
  const auto heavier = test::runCommand("cd '" + outsideDir() + "/work' && '" + exe + "' --set M=3 --check --quiet --render none --out " + dir + "_M3");
  EXPECT_EQ(heavier.code, 0) << heavier.output;
  EXPECT_EQ(test::runCommand("'" + exe + "' --set M=-1 --render none --out " + dir + "_bad").code, 2);
}

TEST(InstalledPackage, FindsTheInstalledModelsAndNamesNoSourceFolder) {
  const std::string dir = test::freshDir(test::testName());
  const auto r = runInstalled("energy_decay --quiet --render none --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string model = test::readSummary(dir)["model_file"];
  EXPECT_EQ(model.rfind(fs::canonical(outsideDir() + "/prefix/share/robosim/models").string(), 0), 0u) << model;
  // The package files an outside project reads name the prefix, never robosim's source tree.
  for (const auto& f : fs::directory_iterator(outsideDir() + "/prefix/lib/cmake/robosim")) {
    std::ifstream in(f.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const std::string& tree : {std::string(ROBOSIM_SOURCE_DIR) + "/core", std::string(ROBOSIM_SCENARIOS_DIR),
                                    std::string("include_roots")}) {
      EXPECT_EQ(text.find(tree), std::string::npos) << f.path() << " names " << tree;
    }
  }
  // The libraries carry the project's version in their SONAME.
  const auto soname = test::runCommand("readelf -d '" + outsideDir() + "/prefix/lib/librobosim_core.so' | grep SONAME");
  EXPECT_NE(soname.output.find("librobosim_core.so.0.3"), std::string::npos) << soname.output;
}

}  // namespace
}  // namespace robosim::outside_test
