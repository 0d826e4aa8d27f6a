#include "campaign/trial_log.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "core/text_file.hpp"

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

std::vector<TrialRecord> recover_trial_log(const std::string& path) {
  const std::string text = read_text_file(path);

  std::vector<TrialRecord> records;
  std::set<uint64_t> seen;
  size_t line_start = 0;
  int line_number = 0;
  while (true) {
    const size_t line_end = text.find('\n', line_start);
    if (line_end == std::string::npos) break;  // nothing, or a line cut short by a kill
    ++line_number;
    TrialRecord record;
    try {
      record = trial_record_from_json(
          nlohmann::json::parse(text.begin() + line_start, text.begin() + line_end));
    } catch (const std::exception& error) {
      throw InputError(path, line_number, "", std::string("not a trial record: ") + error.what());
    }
    if (!seen.insert(record.index).second) {
      throw InputError(path, line_number, "index",
                       "trial " + std::to_string(record.index) + " appears twice");
    }
    records.push_back(std::move(record));
    line_start = line_end + 1;
  }
  if (line_start < text.size()) std::filesystem::resize_file(path, line_start);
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
