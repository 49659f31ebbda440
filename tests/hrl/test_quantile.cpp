// quantile_linear: numpy's default quantile (linear interpolation, Hyndman and Fan's type 7) against values computed
// by hand and by numpy (bit-exact: the same interpolation formula), the edge cases (N = 1, q = 0, q = 1, ties), the
// in-place reordering and the refused inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "finerl/core/quantile.hpp"
#include "finerl/core/rng.hpp"

namespace finerl {
namespace {

double quantile_of(std::vector<double> v, double q) {  // by value: each call gets a fresh copy
  return quantile_linear(v, q);
}

std::string invalid_argument_message(std::vector<double> v, double q) {
  try {
    quantile_linear(v, q);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::invalid_argument";
  return "";
}

// Sorted: -4, -1.25, 0.125, 0.5, 2, 2, 3.5, 6.5, 7, 9.75 (N = 10, h = 9 q).
const std::vector<double> kTen = {3.5, -1.25, 7.0, 0.5, 2.0, 2.0, 9.75, -4.0, 0.125, 6.5};

TEST(QuantileLinear, ByHand) {
  EXPECT_DOUBLE_EQ(quantile_of(kTen, 0.1), -4.0 + 0.9 * 2.75);      // h = 0.9
  EXPECT_DOUBLE_EQ(quantile_of(kTen, 0.25), 0.125 + 0.25 * 0.375);  // h = 2.25
  EXPECT_DOUBLE_EQ(quantile_of(kTen, 0.5), 2.0);                    // h = 4.5, between the tied 2s
  EXPECT_DOUBLE_EQ(quantile_of(kTen, 0.7), 3.5 + 0.3 * 3.0);        // h = 6.3
  EXPECT_DOUBLE_EQ(quantile_of(kTen, 0.9), 7.0 + 0.1 * 2.75);       // h = 8.1
  EXPECT_DOUBLE_EQ(quantile_of({0.3, 0.1, 0.7}, 0.25), 0.2);        // h = 0.5: the midpoint
  EXPECT_DOUBLE_EQ(quantile_of({0.3, 0.1, 0.7}, 0.75), 0.5);        // h = 1.5
  EXPECT_DOUBLE_EQ(quantile_of({0.3, 0.1, 0.7}, 0.5), 0.3);         // h = 1: the median itself
}

// /usr/bin/python3 -c "import numpy as np; x=[3.5,-1.25,7.0,0.5,2.0,2.0,9.75,-4.0,0.125,6.5];
//   [print(q, repr(np.quantile(x,q))) for q in [0,0.1,0.25,0.33,0.5,0.7,0.9,1]]"      (numpy 1.24.2)
// /usr/bin/python3 -c "import numpy as np; x=[1.1,0.1,1.9,0.7,0.3]; [print(repr(np.quantile(x,q))) for q in [0.16,0.17]]"
TEST(QuantileLinear, EqualsNumpyToTheLastBit) {
  EXPECT_EQ(quantile_of(kTen, 0.0), -4.0);
  EXPECT_EQ(quantile_of(kTen, 0.1), -1.525);
  EXPECT_EQ(quantile_of(kTen, 0.25), 0.21875);
  EXPECT_EQ(quantile_of(kTen, 0.33), 0.4887500000000001);
  EXPECT_EQ(quantile_of(kTen, 0.5), 2.0);
  EXPECT_EQ(quantile_of(kTen, 0.7), 4.3999999999999995);
  EXPECT_EQ(quantile_of(kTen, 0.9), 7.274999999999999);
  EXPECT_EQ(quantile_of(kTen, 1.0), 9.75);
  EXPECT_EQ(quantile_of({0.3, 0.1, 0.7}, 0.6), 0.37999999999999995);
  // numpy interpolates from the upper point when h - floor(h) >= 0.5: b - (b - a)(1 - t). Here that differs from
  // a + (b - a) t in the last bit (0.228 and 0.23600000000000002 from the lower point).
  EXPECT_EQ(quantile_of({1.1, 0.1, 1.9, 0.7, 0.3}, 0.16), 0.22799999999999998);
  EXPECT_EQ(quantile_of({1.1, 0.1, 1.9, 0.7, 0.3}, 0.17), 0.236);
}

// /usr/bin/python3 -c "import numpy as np; v=np.array([((i*7919)%1009)/1009.0-0.5 for i in range(1000)]);
//   [print(q, repr(np.quantile(v,q))) for q in [0.1,0.25,0.5,0.9,0.123]]"
// /usr/bin/python3 -c "import numpy as np; t=np.array([(i%7)*0.25 for i in range(50)]);
//   [print(q, repr(np.quantile(t,q))) for q in [0.1,0.25,0.5,0.77,0.9]]"
TEST(QuantileLinear, ThousandValuesAndTiesEqualNumpy) {
  std::vector<double> v(1000);
  for (int i = 0; i < 1000; ++i) v[static_cast<size_t>(i)] = ((i * 7919) % 1009) / 1009.0 - 0.5;
  EXPECT_EQ(quantile_of(v, 0.1), -0.4);
  EXPECT_EQ(quantile_of(v, 0.25), -0.24950445986124875);
  EXPECT_EQ(quantile_of(v, 0.5), 0.000991080277502443);
  EXPECT_EQ(quantile_of(v, 0.9), 0.3990089197224975);
  EXPECT_EQ(quantile_of(v, 0.123), -0.37722794846382557);

  std::vector<double> t(50);  // seven values, many ties
  for (int i = 0; i < 50; ++i) t[static_cast<size_t>(i)] = (i % 7) * 0.25;
  EXPECT_EQ(quantile_of(t, 0.1), 0.0);
  EXPECT_EQ(quantile_of(t, 0.25), 0.25);
  EXPECT_EQ(quantile_of(t, 0.5), 0.75);
  EXPECT_EQ(quantile_of(t, 0.77), 1.25);
  EXPECT_EQ(quantile_of(t, 0.9), 1.5);
}

TEST(QuantileLinear, EdgeCases) {
  for (double q : {0.0, 0.1, 0.5, 0.999, 1.0}) EXPECT_EQ(quantile_of({-2.5}, q), -2.5) << q;  // N = 1
  EXPECT_EQ(quantile_of(kTen, 0.0), -4.0);                                                    // q = 0: min
  EXPECT_EQ(quantile_of(kTen, 1.0), 9.75);                                                    // q = 1: max
  for (double q : {0.0, 0.3, 1.0}) EXPECT_EQ(quantile_of({1.5, 1.5, 1.5, 1.5}, q), 1.5) << q;
  EXPECT_EQ(quantile_of({4.0, 1.0}, 0.5), 2.5);
  EXPECT_EQ(quantile_of({1.0, 4.0}, 0.25), 1.75);
  // Infinities at the far end do not disturb a quantile taken elsewhere.
  EXPECT_EQ(quantile_of({INFINITY, 1.0, 2.0, 3.0, -INFINITY}, 0.5), 2.0);
}

// Against a sort-based evaluation of the same formula on random data, many q: the selection picks the right two
// order statistics. Also: the values are only reordered.
TEST(QuantileLinear, MatchesSortedReferenceOnRandomData) {
  Rng rng(12345);
  for (int trial = 0; trial < 200; ++trial) {
    const auto n = static_cast<size_t>(1 + rng.below(60));
    std::vector<double> v(n);
    for (auto& x : v)
      x = trial % 3 == 0 ? static_cast<double>(rng.below(5)) : rng.normal();  // ties every 3rd
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const double q = trial % 10 == 0 ? (trial % 20 == 0 ? 0.0 : 1.0) : rng.uniform();
    const double h = static_cast<double>(n - 1) * q;
    const auto lo = static_cast<size_t>(std::floor(h));
    const double t = h - std::floor(h);
    const double a = sorted[lo], b = sorted[std::min(lo + 1, n - 1)];
    const double want = t >= 0.5 ? b - (b - a) * (1.0 - t) : a + (b - a) * t;
    std::vector<double> work = v;
    EXPECT_EQ(quantile_linear(work, q), want) << "n " << n << " q " << q;
    std::sort(work.begin(), work.end());
    EXPECT_EQ(work, sorted) << "the values must only be reordered";
  }
}

TEST(QuantileLinear, RefusesBadInput) {
  EXPECT_NE(invalid_argument_message({}, 0.5).find("at least one value"), std::string::npos);
  for (double q : {-0.1, 1.5, std::nan("")}) {
    const std::string m = invalid_argument_message({1.0, 2.0}, q);
    EXPECT_NE(m.find("must be in [0, 1]"), std::string::npos) << m;
  }
  EXPECT_NE(invalid_argument_message({1.0, std::nan(""), 2.0}, 0.5).find("value 1 is NaN"),
            std::string::npos);
}

}  // namespace
}  // namespace finerl
