#include "campaign/campaign_fingerprint.hpp"

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "core/content_hash.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"

namespace handover {
namespace {

YAML::Node parsed_file(const std::string& path) {
  try {
    return YAML::Load(read_text_file(path));
  } catch (const YAML::Exception& error) {
    throw InputError(path, error.mark.line + 1, "", error.msg);
  }
}

}  // namespace

std::string campaign_fingerprint(const CampaignIdentity& campaign) {
  YAML::Node root = YAML::Load(campaign.text);
  for (const std::string& key : campaign.ignored_keys) root.remove(key);
  // Also where the key is absent and a default file stood in: its content is what ran.
  for (const auto& [key, paths] : campaign.named_files) {
    YAML::Node contents(YAML::NodeType::Sequence);
    for (const std::string& path : paths) contents.push_back(parsed_file(path));
    root[key] = contents;
  }
  return campaign.name + "/" + std::to_string(campaign.seed) + "/" +
         std::to_string(content_hash(canonical_yaml(root)));
}

}  // namespace handover
