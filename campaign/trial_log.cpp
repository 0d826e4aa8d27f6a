#include "campaign/trial_log.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace handover {

bool is_indicator(const std::string& verdict) { return verdict.rfind("outcome.", 0) == 0; }

bool any_requirement_failed(const TrialOutcome& outcome) {
  return std::any_of(outcome.verdicts.begin(), outcome.verdicts.end(), [](const auto& verdict) {
    return !verdict.second && !is_indicator(verdict.first);
  });
}

nlohmann::json to_json(const TrialRecord& record) {
  return {{"index", record.index},
          {"verdicts", record.outcome.verdicts},
          {"details", record.outcome.details},
          {"duration_s", record.duration_s}};
}

TrialRecord trial_record_from_json(const nlohmann::json& value) {
  if (!value.is_object()) throw std::invalid_argument("expected a JSON object");
  TrialRecord record;
  try {
    record.index = value.at("index").get<uint64_t>();
    record.outcome.verdicts = value.at("verdicts").get<std::map<std::string, bool>>();
    record.outcome.details = value.value("details", nlohmann::json::object());
    record.duration_s = value.value("duration_s", 0.0);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(error.what());
  }
  return record;
}

void read_trial_log(const std::string& path, const std::function<void(TrialRecord)>& take) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "", "cannot open the trial log");
  // Far above any campaign's size (campaign files allow 10⁹ trials): a bigger index is damage,
  // and would make the bit vector huge.
  constexpr uint64_t kLargestIndex = uint64_t{1} << 40;
  std::vector<bool> seen;
  std::string line;
  uint64_t complete_bytes = 0;
  for (int line_number = 1; std::getline(file, line); ++line_number) {
    if (file.eof()) break;  // no newline: a line cut short by a kill
    TrialRecord record;
    try {
      record = trial_record_from_json(nlohmann::json::parse(line));
    } catch (const std::exception& error) {
      throw InputError(path, line_number, "", std::string("not a trial record: ") + error.what());
    }
    if (record.index > kLargestIndex)
      throw InputError(path, line_number, "index",
                       "trial " + std::to_string(record.index) + " is beyond any campaign");
    if (record.index >= seen.size())
      seen.resize(std::max<uint64_t>(record.index + 1, 2 * seen.size()));
    if (seen[record.index])
      throw InputError(path, line_number, "index",
                       "trial " + std::to_string(record.index) + " appears twice");
    seen[record.index] = true;
    complete_bytes += line.size() + 1;
    take(std::move(record));
  }
  if (file.bad()) throw InputError(path, 0, "", "read failed (I/O error)");
  file.close();
  if (complete_bytes < std::filesystem::file_size(path))
    std::filesystem::resize_file(path, complete_bytes);
}

std::vector<TrialRecord> recover_trial_log(const std::string& path) {
  std::vector<TrialRecord> records;
  read_trial_log(path, [&](TrialRecord record) { records.push_back(std::move(record)); });
  std::sort(records.begin(), records.end(),
            [](const TrialRecord& a, const TrialRecord& b) { return a.index < b.index; });
  return records;
}

TrialLogWriter::TrialLogWriter(const std::string& path)
    : path_(path), stream_(path, std::ios::out | std::ios::app) {
  if (!stream_) throw InputError(path_, 0, "", "cannot open trial log for appending");
}

void TrialLogWriter::append(const TrialRecord& record) {
  stream_ << to_json(record).dump() << '\n' << std::flush;
  if (!stream_) throw InputError(path_, 0, "", "write failed (disk full or I/O error)");
}

}  // namespace handover
