// A simulated value against the seed's printed answer, to the decimals printed.
#include "report/printed_comparison.h"

#include <gtest/gtest.h>

namespace robosim::report {
namespace {

using nlohmann::json;

PrintedAnswer printed(const std::vector<std::string>& texts) {
  PrintedAnswer p;
  for (const auto& t : texts) {
    PrintedScalar s;
    s.text = t;
    char* end = nullptr;
    s.value = std::strtod(t.c_str(), &end);
    s.is_number = !t.empty() && *end == '\0';
    p.components.push_back(s);
  }
  return p;
}

TEST(PrintedComparison, CountsThePrintedDecimals) {
  EXPECT_EQ(printedDecimals("629.8"), 1);
  EXPECT_EQ(printedDecimals("-244.80"), 2);
  EXPECT_EQ(printedDecimals("5"), 0);
  EXPECT_EQ(printedDecimals("+0.05"), 2);
  EXPECT_EQ(printedDecimals("1.5e-3"), 4);
  EXPECT_EQ(printedDecimals("2E-7"), 7);
  EXPECT_EQ(printedDecimals("3e2"), -2);
  EXPECT_DOUBLE_EQ(roundingTolerance("629.8"), 0.05 * 1.0001 + 1e-12);
}

TEST(PrintedComparison, AgreesWithinHalfAUnitOfTheLastPrintedDecimal) {
  // u(0) = 629.85 printed as 629.8: exactly half a unit, the printer's rounding. (The numbers are the
  // comparison's inputs; the scenario derives u(0) itself, scenarios/rp_task_frame_fl/rp_task_frame_fl_test.cc.)
  EXPECT_EQ(comparePrinted(json::array({629.8500000000001, -244.80000000000004}), printed({"629.8", "-244.8"})).agreement,
            Agreement::kAgree);
  EXPECT_EQ(comparePrinted(629.86, printed({"629.8"})).agreement, Agreement::kDiffers);
  EXPECT_EQ(comparePrinted(-0.4527758, printed({"-0.4528"})).agreement, Agreement::kAgree);
  EXPECT_EQ(comparePrinted(3.0e-7, printed({"0"})).agreement, Agreement::kAgree);
  // A whole number printed without a decimal point is an exact figure, not one rounded to +/- 0.5.
  EXPECT_EQ(comparePrinted(json::array({1.45, 0.45, 0.55}), printed({"1", "0", "1"})).agreement, Agreement::kDiffers);
  EXPECT_EQ(comparePrinted(9.49, printed({"9"})).agreement, Agreement::kDiffers);
  EXPECT_EQ(comparePrinted(json::array({1.0, 2.95823e-31, 1.0}), printed({"1", "0", "1"})).agreement, Agreement::kAgree);
  EXPECT_EQ(comparePrinted(9.4, printed({"9."})).agreement, Agreement::kAgree) << "'9.' is rounded to units";
  EXPECT_EQ(comparePrinted(0.0, printed({"0.0000"})).agreement, Agreement::kAgree);
  const Comparison d = comparePrinted(json::array({-2.7411, -4.4002}), printed({"7.6055", "-12.2087"}));
  EXPECT_EQ(d.agreement, Agreement::kDiffers);
  EXPECT_NE(d.detail.find("component 1"), std::string::npos) << d.detail;
}

TEST(PrintedComparison, FlattensNestedListsAndComparesSizes) {
  EXPECT_EQ(comparePrinted(json::parse("[[1, 2], [3, 4]]"), printed({"1", "2", "3", "4"})).agreement, Agreement::kAgree);
  const Comparison c = comparePrinted(json::array({1, 2, 3}), printed({"1", "2"}));
  EXPECT_EQ(c.agreement, Agreement::kDiffers);
  EXPECT_EQ(c.detail, "3 components against 2 printed");
}

TEST(PrintedComparison, ComparesWordsAndBooleansAsText) {
  EXPECT_EQ(comparePrinted(json::array({"bang-coast-bang", "bang-bang"}), printed({"bang-coast-bang", "bang-bang"})).agreement,
            Agreement::kAgree);
  EXPECT_EQ(comparePrinted("right", printed({"left"})).agreement, Agreement::kDiffers);
  EXPECT_EQ(comparePrinted(true, printed({"true"})).agreement, Agreement::kAgree);
  EXPECT_EQ(comparePrinted(false, printed({"true"})).agreement, Agreement::kDiffers);
}

TEST(PrintedComparison, DoesNotJudgeANumberPrintedAsAFormulaNorAStructure) {
  EXPECT_EQ(comparePrinted(0.065844, printed({"16/243"})).agreement, Agreement::kNotComparable);
  EXPECT_EQ(comparePrinted(json(nullptr), printed({"1"})).agreement, Agreement::kNotComparable);  // a NaN in JSON
  EXPECT_EQ(comparePrinted(json::parse(R"([{"a": 1}])"), printed({"1"})).agreement, Agreement::kNotComparable);
}

TEST(PrintedComparison, SkipsComponentsTheSeedDoesNotPrintAndHonoursAStatedTol) {
  PrintedAnswer p = printed({"2.0304", ""});
  p.components[1].missing = true;
  EXPECT_EQ(comparePrinted(json::array({2.03042, 1.0}), p).agreement, Agreement::kAgree);
  EXPECT_EQ(comparePrinted(json::array({2.1, 1.0}), p).agreement, Agreement::kDiffers);
  p.components[0].missing = true;
  EXPECT_EQ(comparePrinted(json::array({2.1, 1.0}), p).agreement, Agreement::kNotComparable);
  // A peak sampled on the dt grid: 2.3190 against the exact 2.3192, within a stated 2e-3.
  PrintedAnswer peak = printed({"2.3192"});
  EXPECT_EQ(comparePrinted(2.3190, peak).agreement, Agreement::kDiffers);
  peak.tol = 2e-3;
  const Comparison c = comparePrinted(2.3190, peak);
  EXPECT_EQ(c.agreement, Agreement::kAgree);
  EXPECT_NE(c.detail.find("stated tol"), std::string::npos) << c.detail;
  EXPECT_EQ(comparePrinted(2.33, peak).agreement, Agreement::kDiffers);
}

}  // namespace
}  // namespace robosim::report
