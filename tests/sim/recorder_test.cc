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
  EXPECT_THROW(r.column("y"), std::out_of_range);
}

}  // namespace
}  // namespace robosim::sim
