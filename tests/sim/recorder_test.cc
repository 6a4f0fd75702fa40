#include "sim/recorder.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace robosim::sim {
namespace {

TEST(Recorder, WritesHeaderAndRoundTripValues) {
  Recorder r({"t", "x"});
  r.addRow({0.0, 0.1});
  r.addRow({0.001, 1.0 / 3.0});
  const std::string path = ::testing::TempDir() + "/log.csv";
  r.writeCsv(path);
  std::ifstream f(path);
  std::string header, row1, row2;
  std::getline(f, header);
  std::getline(f, row1);
  std::getline(f, row2);
  EXPECT_EQ(header, "t,x");
  const double x = std::stod(row2.substr(row2.find(',') + 1));
  EXPECT_EQ(x, 1.0 / 3.0);  // full round-trip precision
  EXPECT_EQ(r.series("x").size(), 2u);
}

TEST(Recorder, RejectsWrongRowSizeAndUnknownColumn) {
  Recorder r({"t", "x"});
  EXPECT_THROW(r.addRow({1.0}), std::invalid_argument);
  try {
    r.column("y");
    FAIL() << "an unknown column was found";
  } catch (const UnknownColumnError& e) {
    // A programming error that names the column and lists those there are.
    EXPECT_NE(std::string(e.what()).find("'y'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("its columns: "), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(r.requireColumns({r.columns().front(), ""}, "a test"));
  EXPECT_THROW(r.requireColumns({r.columns().front(), "nope"}, "a test"), UnknownColumnError);
}

}  // namespace
}  // namespace robosim::sim
