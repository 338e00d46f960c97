#include <drivers/transmit_retry.hpp>
#include <vector>

#include <gtest/gtest.h>

namespace birp::drivers {
namespace {

TEST(TransmitRetry, RetriesABusyQueueWithGrowingWaitsAndCountsThem) {
  BusCounters counters;
  int busy = 2;
  std::vector<std::int64_t> waits;
  const Status s = transmit_with_retry(
      [&] { return busy-- > 0 ? WriteOutcome::Busy : WriteOutcome::Written; },
      [&](std::int64_t us) { waits.push_back(us); }, RetryPolicy{4, 50}, counters);
  EXPECT_EQ(s, Status::Ok);
  EXPECT_EQ(waits, (std::vector<std::int64_t>{50, 100}));
  EXPECT_EQ(counters.sent, 1U);
  EXPECT_EQ(counters.tx_retries, 2U);
  EXPECT_EQ(counters.tx_dropped, 0U);
}

TEST(TransmitRetry, GivesUpAfterTheAttemptsWithoutSpinning) {
  BusCounters counters;
  int writes = 0;
  int waits = 0;
  const Status s = transmit_with_retry(
      [&] {
        ++writes;
        return WriteOutcome::Busy;
      },
      [&](std::int64_t /*us*/) { ++waits; }, RetryPolicy{3, 50}, counters);
  EXPECT_EQ(s, Status::TxBufferFull);
  EXPECT_EQ(writes, 3);
  EXPECT_EQ(waits, 2);  // a wait between every two tries, none after the last
  EXPECT_EQ(counters.tx_dropped, 1U);
  EXPECT_EQ(counters.sent, 0U);
}

TEST(TransmitRetry, AHardErrorIsNotRetried) {
  BusCounters counters;
  int writes = 0;
  const Status s = transmit_with_retry(
      [&] {
        ++writes;
        return WriteOutcome::Failed;
      },
      [](std::int64_t /*us*/) {}, RetryPolicy{}, counters);
  EXPECT_EQ(s, Status::IoError);
  EXPECT_EQ(writes, 1);
}

}  // namespace
}  // namespace birp::drivers
