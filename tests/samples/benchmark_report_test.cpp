// fw::core::BenchmarkReport: the spread of a set of times against the definitions (the median of
// core::median, nearest-rank percentiles), and the per-pass summary against hand-made frames.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "fw/core/benchmark_report.hpp"

namespace {

TEST(BenchmarkReport, PercentilesAreNearestRank) {
  std::vector<double> values;
  for (int i = 100; i >= 1; --i) values.push_back(i);  // 1..100, reversed
  std::shuffle(values.begin(), values.end(), std::mt19937(7));
  const fw::core::Spread s = fw::core::spreadOf(values);
  EXPECT_DOUBLE_EQ(s.median, 50.5);
  EXPECT_DOUBLE_EQ(s.p95, 95.0);  // the 95th of 100 sorted values
  EXPECT_DOUBLE_EQ(s.p99, 99.0);
  const fw::core::Spread one = fw::core::spreadOf({3.0});
  EXPECT_DOUBLE_EQ(one.median, 3.0);
  EXPECT_DOUBLE_EQ(one.p99, 3.0);
  const fw::core::Spread ten = fw::core::spreadOf({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  EXPECT_DOUBLE_EQ(ten.p95, 10.0);  // rank ceil(9.5) = 10
  EXPECT_DOUBLE_EQ(ten.p99, 10.0);
}

TEST(BenchmarkReport, PassesAreSummarisedByNameInFirstMarkOrder) {
  using fw::core::PassTime;
  const std::vector<std::vector<PassTime>> frames = {
      {{"gbuffer", 1.0}, {"lighting", 4.0}},
      {{"gbuffer", 3.0}, {"lighting", 2.0}},
      {{"gbuffer", 2.0}, {"lighting", 6.0}, {"heat-map", 0.5}},
  };
  const fw::core::BenchmarkReport r = fw::core::makeBenchmarkReport("dev", 640, 360, {10.0, 20.0, 40.0}, frames);
  ASSERT_EQ(r.passes.size(), 3u);
  EXPECT_EQ(r.passes[0].first, "gbuffer");
  EXPECT_DOUBLE_EQ(r.passes[0].second.median, 2.0);
  EXPECT_EQ(r.passes[1].first, "lighting");
  EXPECT_DOUBLE_EQ(r.passes[1].second.median, 4.0);
  EXPECT_DOUBLE_EQ(r.passes[1].second.p99, 6.0);
  EXPECT_EQ(r.passes[2].first, "heat-map");
  EXPECT_DOUBLE_EQ(r.passes[2].second.median, 0.5);
  EXPECT_DOUBLE_EQ(r.gpuFrameMs.median, 5.0);  // frame sums 5, 5, 8.5
  EXPECT_DOUBLE_EQ(r.cpuFrameMs.median, 20.0);
  EXPECT_DOUBLE_EQ(r.fps(), 50.0);
  const nlohmann::json j = nlohmann::json::parse(r.json());
  EXPECT_EQ(j["device"], "dev");
  EXPECT_EQ(j["frames"], 3);
  EXPECT_EQ(j["passes"][1]["pass"], "lighting");
  EXPECT_DOUBLE_EQ(j["passes"][1]["median"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(j["cpu_frame_ms"]["p95"].get<double>(), 40.0);
}

}  // namespace
