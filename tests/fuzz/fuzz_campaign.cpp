// Fuzzes the campaign-file reader (properties/campaign_config.hpp), as if the file sat in the
// shipped configs/campaigns/, so its relative task, model and suite names resolve.
#include "fuzz_input.hpp"
#include "properties/campaign_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  handover::fuzz::parse_rejecting_politely(HANDOVER_CONFIG_DIR "/campaigns/fuzz.yaml", [&] {
    handover::CampaignConfig::parse(handover::fuzz::as_text(data, size),
                                    HANDOVER_CONFIG_DIR "/campaigns/fuzz.yaml");
  });
  return 0;
}
