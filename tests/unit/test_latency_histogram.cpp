// Percentiles in fixed memory against the exact ones of the same values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tools/latency_histogram.hpp"

using windloads::tools::LatencyHistogram;

TEST(LatencyHistogram, PercentilesWithinOneBinOfTheExactOnes) {
    std::mt19937_64 rng(7);
    std::lognormal_distribution<double> rtt(std::log(300e-6), 0.8);  // round trips around 300 us
    std::vector<double> v;
    LatencyHistogram h;
    for (int i = 0; i < 200000; ++i) {
        v.push_back(rtt(rng));
        h.add(v.back());
    }
    std::sort(v.begin(), v.end());
    for (double p : {1.0, 50.0, 90.0, 99.0, 99.9}) {
        const double exact = v[static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size()))) - 1];
        EXPECT_NEAR(h.percentile(p) / exact, 1.0, 0.012) << "p" << p;
    }
    EXPECT_EQ(h.percentile(100), v.back());
    EXPECT_EQ(h.count(), v.size());
}

TEST(LatencyHistogram, EmptyExtremeAndNonFiniteValues) {
    LatencyHistogram h;
    EXPECT_TRUE(std::isnan(h.percentile(50)));
    h.add(std::nan(""));
    EXPECT_EQ(h.count(), 0u);
    h.add(1e-9);   // below the lowest bin
    h.add(5000.0); // above the highest
    EXPECT_EQ(h.count(), 2u);
    EXPECT_EQ(h.percentile(100), 5000.0);
    EXPECT_LE(h.percentile(50), 1e-7);
}
