#include "server/http/metrics_writer.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace psoloc {
namespace {

TEST(MetricsWriter, WritesCountersAndGaugesWithHelpTypeAndEscapedLabels) {
  MetricsRegistry registry;
  registry.counter("psoloc_things_total", "Things\\done\nso far", {{"kind", "a\"b\\c\nd"}}).inc(3);
  registry.gauge("psoloc_level", "A level").set(2.5);
  EXPECT_EQ(write_prometheus_text(registry.snapshot()),
            "# HELP psoloc_things_total Things\\\\done\\nso far\n"
            "# TYPE psoloc_things_total counter\n"
            "psoloc_things_total{kind=\"a\\\"b\\\\c\\nd\"} 3\n"
            "# HELP psoloc_level A level\n"
            "# TYPE psoloc_level gauge\n"
            "psoloc_level 2.5\n");
}

TEST(MetricsWriter, WritesHistogramsAsCumulativeBucketsSumAndCount) {
  MetricsRegistry registry;
  Histogram& h = registry.histogram("psoloc_t_seconds", "Time", {0.125, 0.25, 1.0}, {{"s", "x"}});
  for (double v : {0.0625, 0.125, 0.1875, 0.5, 7.0}) h.observe(v);  // exact in binary
  EXPECT_EQ(write_prometheus_text(registry.snapshot()),
            "# HELP psoloc_t_seconds Time\n"
            "# TYPE psoloc_t_seconds histogram\n"
            "psoloc_t_seconds_bucket{s=\"x\",le=\"0.125\"} 2\n"  // le is "<=": 0.125 counts
            "psoloc_t_seconds_bucket{s=\"x\",le=\"0.25\"} 3\n"
            "psoloc_t_seconds_bucket{s=\"x\",le=\"1\"} 4\n"
            "psoloc_t_seconds_bucket{s=\"x\",le=\"+Inf\"} 5\n"
            "psoloc_t_seconds_sum{s=\"x\"} 7.875\n"
            "psoloc_t_seconds_count{s=\"x\"} 5\n");
}

TEST(MetricsWriter, OmitsFamiliesWithoutSeriesAndKeepsRegistrationOrder) {
  MetricsRegistry registry;
  registry.gauge("psoloc_b", "B").set(1);
  registry.counter("psoloc_a_total", "A", {{"code", "OK"}}).inc();
  registry.counter("psoloc_a_total", "A", {{"code", "NOT_FOUND"}}).inc(2);
  const std::string text = write_prometheus_text(registry.snapshot());
  EXPECT_LT(text.find("psoloc_b 1"), text.find("psoloc_a_total{"));
  // Samples of one family in label order.
  EXPECT_LT(text.find("code=\"NOT_FOUND\"} 2"), text.find("code=\"OK\"} 1"));
  EXPECT_EQ(
      write_prometheus_text({MetricFamilySnapshot{"psoloc_empty", "E", MetricType::kGauge, {}}}),
      "");
}

TEST(MetricsRegistry, ReturnsTheSameSeriesForTheSameNameAndLabels) {
  MetricsRegistry registry;
  Counter& a = registry.counter("psoloc_x_total", "X", {{"l", "1"}});
  Counter& b = registry.counter("psoloc_x_total", "X", {{"l", "1"}});
  Counter& c = registry.counter("psoloc_x_total", "X", {{"l", "2"}});
  EXPECT_EQ(&a, &b);
  EXPECT_NE(&a, &c);
}

TEST(MetricsRegistry, CountsEveryIncrementFromManyThreads) {
  MetricsRegistry registry;
  Counter& counter = registry.counter("psoloc_n_total", "N");
  Histogram& histogram = registry.histogram("psoloc_h", "H", {0.5});
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 10000; ++i) {
        counter.inc();
        histogram.observe(i % 2 == 0 ? 0.25 : 0.75);
      }
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(counter.value(), 40000U);
  const Histogram::Snapshot s = histogram.snapshot();
  EXPECT_EQ(s.count, 40000U);
  EXPECT_EQ(s.cumulative[0], 20000U);
  EXPECT_DOUBLE_EQ(s.sum, 20000 * 0.25 + 20000 * 0.75);
}

}  // namespace
}  // namespace psoloc
