// Pchip against SciPy's PchipInterpolator (reference vectors written by
// make_pchip_reference.py) and against the hand vectors of PHYSICS.md.
#include "Pchip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct ReferenceCase
{
  std::string name;
  std::map<std::string, std::vector<double>> rows;
};

std::vector<ReferenceCase> readReference()
{
  const std::string path = std::string(MRNAV_TEST_DIR) + "/data/pchip_reference.txt";
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot open " + path);
  }
  std::vector<ReferenceCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "case") {
      cases.emplace_back();
      words >> cases.back().name;
    } else if (key != "end") {
      std::vector<double>& row = cases.back().rows[key];
      std::string token;
      while (words >> token) {
        row.push_back(std::stod(token));
      }
    }
  }
  return cases;
}

double scaleOf(const std::vector<double>& v)
{
  double s = 0.0;
  for (double x : v) {
    s = std::max(s, std::abs(x));
  }
  return std::max(s, 1.0);
}

TEST(Pchip, MatchesScipyReference)
{
  const std::vector<ReferenceCase> cases = readReference();
  ASSERT_GE(cases.size(), 10u);
  for (const ReferenceCase& c : cases) {
    SCOPED_TRACE(c.name);
    const auto& x = c.rows.at("x");
    const auto& y = c.rows.at("y");
    const mrnav::Pchip p(x, y);

    const auto& slopes = c.rows.at("slopes");
    ASSERT_EQ(p.slopes().size(), slopes.size());
    for (std::size_t k = 0; k < slopes.size(); ++k) {
      EXPECT_NEAR(p.slopes()[k], slopes[k], 1e-12 * scaleOf(slopes)) << "node " << k;
    }

    const auto& query = c.rows.at("query");
    const char* labels[] = { "value", "d1", "d2", "d3" };
    for (int order = 0; order <= 3; ++order) {
      const auto& expected = c.rows.at(labels[order]);
      ASSERT_EQ(expected.size(), query.size());
      // Relative to the magnitude of that quantity over the case; higher
      // derivatives are larger, and their rounding scales with them.
      const double tol = 1e-12 * scaleOf(expected);
      for (std::size_t q = 0; q < query.size(); ++q) {
        EXPECT_NEAR(p.derivative(query[q], order), expected[q], tol)
          << labels[order] << " at x = " << query[q];
      }
    }
  }
}

TEST(Pchip, HandVectorsFromPhysicsNotes)
{
  const mrnav::Pchip a({ 0, 1, 2, 3 }, { 0, 1, 1, 2 });
  const std::vector<double> expectedA = { 1.5, 0.0, 0.0, 1.5 };
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.slopes()[k], expectedA[k], 1e-15);
  }
  const mrnav::Pchip b({ 0, 1, 3 }, { 0, 2, 3 });
  EXPECT_NEAR(b.slopes()[0], 2.5, 1e-15);
  EXPECT_NEAR(b.slopes()[1], 6.0 / 7.0, 1e-15);
  EXPECT_NEAR(b.slopes()[2], 0.0, 1e-15);
}

TEST(Pchip, InterpolatesNodesAndSlopes)
{
  const std::vector<double> x = { -1.0, 0.2, 0.7, 2.0, 2.1, 4.0 };
  const std::vector<double> y = { 3.0, -1.0, 0.5, 0.4, 2.0, 1.0 };
  const mrnav::Pchip p(x, y);
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_NEAR(p.value(x[k]), y[k], 1e-14);
    // Continuity of the first derivative: left and right limits agree.
    EXPECT_NEAR(p.derivative(x[k] - 1e-9), p.slopes()[k], 1e-6);
    EXPECT_NEAR(p.derivative(x[k] + 1e-9), p.slopes()[k], 1e-6);
  }
}

TEST(Pchip, TwoPointsIsLinearAndExtrapolatesLinearly)
{
  const mrnav::Pchip p({ 1.0, 3.0 }, { 2.0, 6.0 });
  EXPECT_DOUBLE_EQ(p.value(2.0), 4.0);
  EXPECT_DOUBLE_EQ(p.value(5.0), 10.0);
  EXPECT_DOUBLE_EQ(p.value(-1.0), -2.0);
  EXPECT_DOUBLE_EQ(p.derivative(0.0, 1), 2.0);
  EXPECT_DOUBLE_EQ(p.derivative(2.0, 2), 0.0);
}

TEST(Pchip, MonotoneDataGiveMonotoneInterpolant)
{
  const std::vector<double> x = { 0.0, 0.5, 0.6, 2.0, 5.0, 5.1, 7.0 };
  const std::vector<double> y = { 0.0, 0.1, 3.0, 3.0, 3.5, 9.0, 9.1 };
  const mrnav::Pchip p(x, y);
  double previous = p.value(x.front());
  for (int i = 1; i <= 7000; ++i) {
    const double v = p.value(7.0 * i / 7000.0);
    EXPECT_GE(v, previous - 1e-14);
    previous = v;
  }
}

TEST(Pchip, IntegralIsExact)
{
  // Cubic data with slopes given exactly: the Hermite spline is the cubic.
  auto f = [](double t) { return 2.0 * t * t * t - t + 0.5; };
  auto df = [](double t) { return 6.0 * t * t - 1.0; };
  const std::vector<double> x = { -1.0, 0.0, 0.3, 2.0 };
  std::vector<double> y, d;
  for (double t : x) {
    y.push_back(f(t));
    d.push_back(df(t));
  }
  const mrnav::Pchip p = mrnav::Pchip::fromSlopes(x, y, d);
  // F(t) = t^4/2 - t^2/2 + t/2
  auto F = [](double t) { return 0.5 * t * t * t * t - 0.5 * t * t + 0.5 * t; };
  EXPECT_NEAR(p.integral(), F(2.0) - F(-1.0), 1e-13);
  EXPECT_NEAR(p.value(1.1), f(1.1), 1e-13);
  EXPECT_NEAR(p.derivative(1.1, 3), 12.0, 1e-12);
}

TEST(Pchip, PeriodicIsC1AcrossTheSeamAndDoesNotOvershoot)
{
  const std::vector<double> x = { 0.0, 0.1, 0.35, 0.5, 0.8, 1.0 };
  const std::vector<double> y = { 1.0, 2.0, 4.0, 3.0, 0.5, 1.0 };
  const mrnav::Pchip p = mrnav::Pchip::periodic(x, y);
  EXPECT_DOUBLE_EQ(p.slopes().front(), p.slopes().back());
  // Seam slope is the interior formula on the wrapped secants (0.2 and 0.1 wide).
  const double mLeft = (1.0 - 0.5) / 0.2, mRight = (2.0 - 1.0) / 0.1;
  const double w1 = 2 * 0.1 + 0.2, w2 = 0.1 + 2 * 0.2;
  EXPECT_NEAR(p.slopes().front(), (w1 + w2) / (w1 / mLeft + w2 / mRight), 1e-14);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double lo = std::min(y[k], y[k + 1]), hi = std::max(y[k], y[k + 1]);
    for (int i = 0; i <= 200; ++i) {
      const double v = p.value(x[k] + (x[k + 1] - x[k]) * i / 200.0);
      EXPECT_GE(v, lo - 1e-14);
      EXPECT_LE(v, hi + 1e-14);
    }
  }
  EXPECT_THROW(mrnav::Pchip::periodic({ 0, 1, 2 }, { 0, 1, 2 }), std::invalid_argument);
}

TEST(Pchip, RejectsBadInput)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mrnav::Pchip({ 0.0 }, { 1.0 }), std::invalid_argument);
  EXPECT_THROW(mrnav::Pchip({ 0.0, 1.0 }, { 1.0 }), std::invalid_argument);
  EXPECT_THROW(mrnav::Pchip({ 0.0, 1.0, 1.0 }, { 1.0, 2.0, 3.0 }), std::invalid_argument);
  EXPECT_THROW(mrnav::Pchip({ 0.0, 2.0, 1.0 }, { 1.0, 2.0, 3.0 }), std::invalid_argument);
  EXPECT_THROW(mrnav::Pchip({ 0.0, nan, 1.0 }, { 1.0, 2.0, 3.0 }), std::invalid_argument);
  EXPECT_THROW(mrnav::Pchip({ 0.0, 1.0 }, { nan, 2.0 }), std::invalid_argument);
  const mrnav::Pchip p({ 0.0, 1.0 }, { 0.0, 1.0 });
  EXPECT_THROW(p.value(nan), std::invalid_argument);
  try {
    mrnav::Pchip({ 0.0, 2.0, 1.0 }, { 1.0, 2.0, 3.0 });
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("increasing"), std::string::npos);
  }
}

TEST(Pchip, EigenConstructorAgreesWithStdVector)
{
  Eigen::VectorXd x(4), y(4);
  x << 0.0, 1.0, 1.5, 4.0;
  y << 1.0, -1.0, 0.0, 2.0;
  const mrnav::Pchip a = mrnav::Pchip::fromEigen(x, y);
  const mrnav::Pchip b({ 0.0, 1.0, 1.5, 4.0 }, { 1.0, -1.0, 0.0, 2.0 });
  for (double t : { -0.5, 0.3, 1.2, 3.9, 4.5 }) {
    EXPECT_EQ(a.value(t), b.value(t));
  }
}

} // namespace
