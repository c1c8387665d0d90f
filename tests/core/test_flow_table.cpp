// The flow-waveform text parser: layouts (blanks, commas, semicolons, a
// header, comments, a byte-order mark, CRLF), units and time scale, and one
// precise message, naming the line, for each kind of bad input.
#include "FlowTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

using mrnav::FlowTableOptions;
using mrnav::parseFlowTable;

// The message parseFlowTable throws, or "" when it does not throw.
std::string errorOf(const std::string& text,
                    const FlowTableOptions& options = {},
                    const std::string& source = std::string())
{
  try {
    parseFlowTable(text, options, source);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return std::string();
}

} // namespace

TEST(FlowTable, RightAlignedBlanksAsSimVascularWritesThem)
{
  const auto table = parseFlowTable("   0.000   1.5\n\t0.250\t  2.5  \n   0.500   1.5", {});
  ASSERT_EQ(table.time_s.size(), 3u);
  EXPECT_EQ(table.time_s[1], 0.25);
  EXPECT_EQ(table.flow_ml_per_s[1], 2.5);
  EXPECT_EQ(table.period_s, 0.5);
  EXPECT_DOUBLE_EQ(table.meanFlow_ml_per_s, 2.0);
  EXPECT_EQ(table.minimumFlow_ml_per_s, 1.5);
  EXPECT_EQ(table.maximumFlow_ml_per_s, 2.5);
  EXPECT_TRUE(table.header.empty());
  EXPECT_TRUE(table.warning.empty());
}

TEST(FlowTable, CsvWithHeaderCommentsBomAndCrlf)
{
  FlowTableOptions options;
  options.timeColumn = 1;
  options.flowColumn = 2;
  options.timeScale = 0.001;
  options.flowUnit = mrnav::kFlowUnitLitresPerMinute;
  const auto table = parseFlowTable("\xEF\xBB\xBF# exported\r\n"
                                    "\n"
                                    "index, time_ms, flow_l_per_min\r\n"
                                    "0, 0, 0.3 # start\r\n"
                                    "1, 250, 0.6,\r\n"
                                    "2, 1000,0.3\r\n",
                                    options);
  ASSERT_EQ(table.time_s.size(), 3u);
  EXPECT_EQ(table.header, "index, time_ms, flow_l_per_min");
  EXPECT_NEAR(table.time_s[1], 0.25, 1e-15);
  EXPECT_NEAR(table.flow_ml_per_s[0], 5.0, 1e-12); // 0.3 l/min
  EXPECT_NEAR(table.flow_ml_per_s[1], 10.0, 1e-12);
  // Trapezoid: (7.5 * 0.25 + 7.5 * 0.75) / 1.
  EXPECT_NEAR(table.meanFlow_ml_per_s, 7.5, 1e-12);
  EXPECT_NEAR(table.sourceMean, 0.45, 1e-12);
}

TEST(FlowTable, DelimiterFromTheFirstDataLineNotTheHeader)
{
  // The header has a comma, the data blanks: Auto must split on blanks.
  const auto table = parseFlowTable("time flow, ml/s\n0 1\n1 3\n", {});
  ASSERT_EQ(table.time_s.size(), 2u);
  EXPECT_EQ(table.header, "time flow, ml/s");
  EXPECT_EQ(table.flow_ml_per_s[1], 3.0);

  // ';' wins over ',': a decimal comma stays in its field (and is refused).
  EXPECT_EQ(parseFlowTable("t;q\n0;1\n1;2\n", {}).flow_ml_per_s[1], 2.0);
  EXPECT_EQ(errorOf("t;q\n0;1,5\n1;2\n"), "line 2: '1,5' in column 1 is not a number");
}

TEST(FlowTable, UnitsAndNormalisedWaveforms)
{
  FlowTableOptions options;
  options.flowUnit = mrnav::kFlowUnitCubicMetresPerSecond;
  EXPECT_NEAR(parseFlowTable("0 4.5e-6\n1 4.5e-6\n", options).flow_ml_per_s[0], 4.5, 1e-12);

  options.flowUnit = mrnav::kFlowUnitNormalised;
  options.meanFlow_ml_per_s = 4.0;
  auto table = parseFlowTable("0 0.5\n0.5 1.5\n1 0.5\n", options);
  EXPECT_NEAR(table.meanFlow_ml_per_s, 4.0, 1e-12);
  EXPECT_TRUE(table.warning.empty());
  table = parseFlowTable("0 2\n1 2\n", options, "q.txt");
  EXPECT_EQ(table.warning,
            "'q.txt': the normalised values average 2, not 1; the mean flow will "
            "be 8 ml/s rather than MeanFlow 4 ml/s");
  EXPECT_EQ(std::string(mrnav::flowTableUnitName(3)), "normalised");
  EXPECT_EQ(mrnav::flowTableUnitName(4), nullptr);
}

TEST(FlowTable, MessagesNameTheLineAndTheSource)
{
  EXPECT_EQ(errorOf("0 1\n0.2 2\n\n# c\n0.1 3\n", {}, "f.csv"),
            "'f.csv' line 5: time 0.1 s does not increase (previous sample at 0.2 s); samples "
            "must be in strictly increasing time");
  EXPECT_EQ(errorOf("0 1\n0.1 nan\n"), "line 2: NaN or infinite value (time 0.1, flow nan)");
  EXPECT_EQ(errorOf("0 1\n0.1 -inf\n"), "line 2: NaN or infinite value (time 0.1, flow -inf)");
  EXPECT_EQ(errorOf("t q\n0 1\n0.1 x\n"), "line 3: 'x' in column 1 is not a number");
  EXPECT_EQ(errorOf("t q\n0 1\ny 2\n"), "line 3: 'y' in column 0 is not a number");
  EXPECT_EQ(errorOf("0 1\n0.1\n"),
            "line 2 has 1 column(s); TimeColumn 0 or FlowColumn 1 is out of range (columns are "
            "counted from 0)");
  EXPECT_EQ(errorOf(""), "the text has 0 numeric row(s); a waveform needs at least 2");
  EXPECT_EQ(errorOf("# only\n\n", {}, "e.csv"),
            "'e.csv' has 0 numeric row(s); a waveform needs at least 2");
  EXPECT_EQ(errorOf("time flow\n0 1\n"),
            "the text has 1 numeric row(s); a waveform needs at least 2");
  // A second non-numeric line is not a header.
  EXPECT_EQ(errorOf("time flow\nunit unit\n0 1\n"), "line 2: 'unit' in column 0 is not a number");
  // Whitespace mode keeps "0;1" as one field.
  FlowTableOptions whitespace;
  whitespace.delimiterMode = mrnav::kFlowDelimiterWhitespace;
  EXPECT_EQ(errorOf("t;q\n0;1\n0.5;2\n", whitespace),
            "line 2 has 1 column(s); TimeColumn 0 or FlowColumn 1 is out of range (columns are "
            "counted from 0)");
}

TEST(FlowTable, ValuesThatOverflowOnceConverted)
{
  FlowTableOptions options;
  options.timeScale = 1e10;
  EXPECT_EQ(errorOf("0 1\n1e300 2\n", options),
            "line 2: time inf s or flow 2 ml/s overflows once converted (TimeScale 1e+10, "
            "factor 1 to ml/s)");
  options = {};
  options.flowUnit = mrnav::kFlowUnitCubicMetresPerSecond;
  EXPECT_NE(errorOf("0 1e303\n1 2\n", options).find("line 1: time 0 s or flow inf ml/s"),
            std::string::npos);
}

TEST(FlowTable, OptionsAreCheckedBeforeTheText)
{
  FlowTableOptions options;
  options.flowUnit = 7;
  EXPECT_EQ(errorOf("0 1\n1 2\n", options),
            "unknown FlowUnit 7 (0 m3/s, 1 ml/s = cm3/s, 2 l/min, 3 normalised)");
  options = {};
  options.delimiterMode = -1;
  EXPECT_EQ(errorOf("", options),
            "unknown DelimiterMode -1 (0 auto, 1 whitespace, 2 comma, 3 "
            "semicolon)");
  options = {};
  options.flowColumn = -2;
  EXPECT_EQ(errorOf("", options), "column indices must be 0 or more (TimeColumn 0, FlowColumn -2)");
  options = {};
  options.flowColumn = 0;
  EXPECT_EQ(errorOf("", options),
            "TimeColumn and FlowColumn are both 0; time and flow must come from different columns");
  options = {};
  options.timeScale = std::nan("");
  EXPECT_EQ(errorOf("", options), "TimeScale must be a positive number (got nan)");
  options = {};
  options.flowUnit = mrnav::kFlowUnitNormalised;
  options.meanFlow_ml_per_s = 0.0;
  EXPECT_EQ(errorOf("", options),
            "MeanFlow must be a positive flow in ml/s to scale a normalised "
            "waveform (got 0)");
  // The unit is not checked against MeanFlow unless it is normalised.
  options.flowUnit = mrnav::kFlowUnitMillilitresPerSecond;
  EXPECT_EQ(errorOf("0 1\n1 2\n", options), "");
}

TEST(FlowTable, LineHelpersForCanReadFile)
{
  EXPECT_EQ(mrnav::flowTableLineContent("\xEF\xBB\xBF 0 1 # c\r", true), "0 1");
  EXPECT_EQ(mrnav::flowTableLineContent("\xEF\xBB\xBF 0 1", false), "\xEF\xBB\xBF 0 1");
  EXPECT_TRUE(mrnav::flowTableLineIsNumeric("0, +1.5"));
  EXPECT_TRUE(mrnav::flowTableLineIsNumeric("0;1;2"));
  EXPECT_FALSE(mrnav::flowTableLineIsNumeric("0"));
  EXPECT_FALSE(mrnav::flowTableLineIsNumeric("time flow"));
  EXPECT_FALSE(mrnav::flowTableLineIsNumeric("0 1 x"));
}
