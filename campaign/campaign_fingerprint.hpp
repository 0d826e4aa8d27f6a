#pragma once
// What identifies a campaign for resume: its name, its seed and a hash of everything its trials
// depend on. That is the campaign file's parsed content (comments, layout and key order do not
// count) with each file it names replaced by that file's parsed content, so a campaign is the
// same wherever its files live and another one when a model, task or suite it names has changed
// (resuming then would mix trials of two models in one estimate).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace handover {

struct CampaignIdentity {
  std::string name;
  uint64_t seed = 0;
  std::string text;  // the campaign file's bytes
  // Keys whose value names files (a path or a list of paths), with the files as resolved (or
  // the default file used when the key is absent).
  std::map<std::string, std::vector<std::string>> named_files;
  // Keys that judge the trials without changing them (requirements, what to keep).
  std::vector<std::string> ignored_keys;
};

// "name/seed/hash". Throws InputError when a named file cannot be read or parsed.
std::string campaign_fingerprint(const CampaignIdentity& campaign);

}  // namespace handover
