#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include "campaign/index_order.hpp"

namespace handover {
namespace {

TrialRecord record(uint64_t index) {
  TrialRecord r;
  r.index = index;
  return r;
}

// Whatever order the records come in, they leave as 0, 1, 2, ...; only those ahead of a gap
// are held, and a shuffle within windows of w holds fewer than w.
TEST(IndexOrder, HandsRecordsOnInIndexOrderHoldingOnlyThoseAheadOfAGap) {
  for (const uint64_t seed : {1u, 2u, 3u}) {
    std::vector<uint64_t> arrival(1000);
    std::iota(arrival.begin(), arrival.end(), 0);
    std::mt19937_64 random(seed);
    constexpr size_t kWindow = 8;
    for (size_t start = 0; start < arrival.size(); start += kWindow)
      std::shuffle(arrival.begin() + start, arrival.begin() + start + kWindow, random);
    std::vector<uint64_t> taken;
    IndexOrder order([&](const TrialRecord& r) { taken.push_back(r.index); });
    size_t most_held = 0;
    for (uint64_t index : arrival) {
      order.add(record(index));
      most_held = std::max(most_held, order.held());
    }
    std::vector<uint64_t> expected(arrival.size());
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_EQ(taken, expected) << "seed " << seed;
    EXPECT_LT(most_held, kWindow) << "seed " << seed;
    EXPECT_EQ(order.held(), 0u);
    EXPECT_EQ(order.next_index(), arrival.size());
  }
}

TEST(IndexOrder, AGapHoldsEverythingAfterIt) {
  std::vector<uint64_t> taken;
  IndexOrder order([&](const TrialRecord& r) { taken.push_back(r.index); });
  for (uint64_t index : {1, 2, 3}) order.add(record(index));
  EXPECT_TRUE(taken.empty());
  EXPECT_EQ(order.held(), 3u);
  order.add(record(0));
  EXPECT_EQ(taken, (std::vector<uint64_t>{0, 1, 2, 3}));
}

TEST(IndexOrder, ARecordTwiceIsALogicError) {
  IndexOrder order([](const TrialRecord&) {});
  order.add(record(0));
  EXPECT_THROW(order.add(record(0)), std::logic_error);
  order.add(record(2));
  EXPECT_THROW(order.add(record(2)), std::logic_error);
}

}  // namespace
}  // namespace handover
