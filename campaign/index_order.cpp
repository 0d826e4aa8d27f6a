#include "campaign/index_order.hpp"

#include <stdexcept>
#include <string>

namespace handover {

void IndexOrder::add(TrialRecord record) {
  if (record.index < next_ || held_.count(record.index))
    throw std::logic_error("trial " + std::to_string(record.index) + " was handed on twice");
  if (record.index != next_) {
    const uint64_t index = record.index;
    held_.emplace(index, std::move(record));
    return;
  }
  take_(record);
  ++next_;
  for (auto first = held_.begin(); first != held_.end() && first->first == next_;
       first = held_.erase(first), ++next_)
    take_(first->second);
}

}  // namespace handover
