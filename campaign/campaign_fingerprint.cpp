#include "campaign/campaign_fingerprint.hpp"

#include "core/config.hpp"
#include "core/content_hash.hpp"
#include "core/text_file.hpp"

namespace handover {

std::string campaign_fingerprint(const CampaignIdentity& campaign) {
  YAML::Node root = parse_yaml(campaign.text, campaign.name);
  for (const std::string& key : campaign.ignored_keys) root.remove(key);
  // Also where the key is absent and a default file stood in: its content is what ran.
  for (const auto& [key, paths] : campaign.named_files) {
    YAML::Node contents(YAML::NodeType::Sequence);
    for (const std::string& path : paths)
      contents.push_back(parse_yaml(read_text_file(path), path));
    root[key] = contents;
  }
  return campaign.name + "/" + std::to_string(campaign.seed) + "/" +
         std::to_string(content_hash(canonical_yaml(root)));
}

}  // namespace handover
