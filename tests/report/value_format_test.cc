// summary.json values as the page shows them.
#include "report/value_format.h"

#include <gtest/gtest.h>

namespace robosim::report {
namespace {

using nlohmann::json;

TEST(ValueFormat, NumbersToSixSignificantDigits) {
  EXPECT_EQ(formatNumber(629.8500000000001), "629.85");
  EXPECT_EQ(formatNumber(-244.80000000000004), "-244.8");
  EXPECT_EQ(formatNumber(1.4689804928025296e-11), "1.46898e-11");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(0.3333333333333333), "0.333333");
  EXPECT_EQ(formatNumber(1.0 / 0.0), "inf");
  EXPECT_EQ(formatInline(json(3000)), "3000");
}

TEST(ValueFormat, ListsInParenthesesTablesOneRowALine) {
  EXPECT_EQ(formatInline(json::array({0.6962000114971104, 0.5})), "(0.6962, 0.5)");
  EXPECT_EQ(formatInline(json::array({"bang-coast-bang", "bang-bang"})), "(bang-coast-bang, bang-bang)");
  EXPECT_EQ(formatInline(true), "true");
  EXPECT_EQ(formatInline("+y"), "+y");
  EXPECT_EQ(formatLines(json::array({1, 2})), std::vector<std::string>{"(1, 2)"});
  const auto dh = formatLines(json::parse(R"([{"a": 0.0, "alpha": 1.5707963267948966}, {"a": 0.015, "alpha": 0}])"));
  ASSERT_EQ(dh.size(), 2u);
  EXPECT_EQ(dh[0], "a = 0, alpha = 1.5708");
  EXPECT_EQ(dh[1], "a = 0.015, alpha = 0");
  EXPECT_EQ(formatLines(json::parse("[[1, 2], [3, 4]]")), (std::vector<std::string>{"(1, 2)", "(3, 4)"}));
}

}  // namespace
}  // namespace robosim::report
