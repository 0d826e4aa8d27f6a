#include "core/modes.hpp"

namespace handover {
namespace {

constexpr std::array<std::string_view, kGraspModeCount> kModeNames = {"empty", "WAM2", "both"};
constexpr std::array<std::string_view, kHandCommandCount> kCommandNames = {
    "WAM1-OPEN", "WAM1-CLOSE", "WAM2-OPEN", "WAM2-CLOSE"};

template <typename Names>
std::string join(const Names& names) {
  std::string text;
  for (const auto& name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

}  // namespace

std::string_view to_string(GraspMode mode) { return kModeNames[static_cast<int>(mode)]; }
std::string_view to_string(HandCommand command) { return kCommandNames[static_cast<int>(command)]; }

std::optional<GraspMode> parse_grasp_mode(std::string_view text) {
  for (int i = 0; i < kGraspModeCount; ++i)
    if (kModeNames[i] == text) return static_cast<GraspMode>(i);
  return std::nullopt;
}

std::optional<HandCommand> parse_hand_command(std::string_view text) {
  for (int i = 0; i < kHandCommandCount; ++i)
    if (kCommandNames[i] == text) return static_cast<HandCommand>(i);
  return std::nullopt;
}

std::string grasp_mode_names() { return join(kModeNames); }
std::string hand_command_names() { return join(kCommandNames); }

}  // namespace handover
