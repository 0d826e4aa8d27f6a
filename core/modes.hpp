#pragma once
// The vocabulary of the hand-over task: WAM2's grasp modes and the hand commands.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace handover {

// WAM2's grasp state (paper Sec. 4.2).
enum class GraspMode { empty = 0, WAM2 = 1, both = 2 };
inline constexpr int kGraspModeCount = 3;
inline constexpr std::array<GraspMode, kGraspModeCount> kGraspModes = {
    GraspMode::empty, GraspMode::WAM2, GraspMode::both};

enum class HandCommand { WAM1_OPEN = 0, WAM1_CLOSE = 1, WAM2_OPEN = 2, WAM2_CLOSE = 3 };
inline constexpr int kHandCommandCount = 4;
inline constexpr std::array<HandCommand, kHandCommandCount> kHandCommands = {
    HandCommand::WAM1_OPEN, HandCommand::WAM1_CLOSE, HandCommand::WAM2_OPEN,
    HandCommand::WAM2_CLOSE};

// Whose hand a command moves (0: WAM1, 1: WAM2), and whether it shuts it.
inline int commanded_hand(HandCommand command) {
  return command == HandCommand::WAM1_OPEN || command == HandCommand::WAM1_CLOSE ? 0 : 1;
}
inline bool shuts_hand(HandCommand command) {
  return command == HandCommand::WAM1_CLOSE || command == HandCommand::WAM2_CLOSE;
}

std::string_view to_string(GraspMode mode);
std::string_view to_string(HandCommand command);
std::optional<GraspMode> parse_grasp_mode(std::string_view text);
std::optional<HandCommand> parse_hand_command(std::string_view text);

// "empty, WAM2, both": for error messages that list what is allowed.
std::string grasp_mode_names();
std::string hand_command_names();

}  // namespace handover
