#pragma once
// Trial records arrive in the order trials finish; reductions whose result must not depend on
// thread or rank timing (floating-point sums, "the first N failures") want them in index order.
// IndexOrder hands them on as 0, 1, 2, ..., holding only the records that arrive ahead of a
// gap: with trials dispatched in index order that is a few per worker, whatever the campaign's
// size.
#include <cstdint>
#include <functional>
#include <map>

#include "campaign/trial_log.hpp"

namespace handover {

class IndexOrder {
 public:
  using Take = std::function<void(const TrialRecord&)>;
  explicit IndexOrder(Take take) : take_(std::move(take)) {}

  // Hands on `record` and every held one that now follows without a gap; holds it otherwise.
  void add(TrialRecord record);

  uint64_t next_index() const { return next_; }  // all trials below it were handed on
  size_t held() const { return held_.size(); }

 private:
  Take take_;
  uint64_t next_ = 0;
  std::map<uint64_t, TrialRecord> held_;
};

}  // namespace handover
