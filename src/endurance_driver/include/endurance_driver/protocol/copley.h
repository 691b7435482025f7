// Copley Controls servo amplifier ASCII command interface (Accelnet, Xenus, Stepnet).
//
// Implements "Copley Controls ASCII Programmer's Guide" (P/N 16-01091), chapter 2 "ASCII
// Command Format" and chapter 3 "Command Reference", with register numbers from the "Copley
// Parameter Dictionary" (P/N 16-01196):
//   commands (host -> amplifier), one per line ended by CR:
//     [node ' '] 'g' ' ' 'r0x' <hex id>                 get a RAM parameter
//     [node ' '] 's' ' ' 'r0x' <hex id> ' ' <decimal>   set a RAM parameter
//     [node ' '] 't' ' ' <decimal>                      trajectory (t 1 = start move,
//                                                       t 0 = abort move)
//   replies (amplifier -> host), one per command, ended by CR:
//     'v' ' ' <decimal>     value of a get        'ok'   command accepted
//     'e' ' ' <decimal>     error code (e.g. 3 = unknown command, 10 = value out of range)
// Registers used by the spooler: 0x32 actual motor position [encoder counts], 0x38 actual
// motor current [0.01 A], 0xA0 event status register (bit field), 0xA4 latched fault register
// (write ones to clear), 0x24 desired state (0 disabled, 11 programmed velocity, 21 position
// via trajectory generator), 0x2F programmed velocity [0.1 counts/s], trajectory 0xC8 profile
// type, 0xCA position [counts], 0xCB max velocity [0.1 counts/s], 0xCC/0xCD acceleration and
// deceleration [10 counts/s^2].
// Replies do not name the register; the parser pairs them in order with the commands sent,
// which the caller reports with expect(). The protocol has no checksum and no time stamp.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "endurance_driver/protocol/line_framer.h"
#include "endurance_driver/protocol/parser_stats.h"

namespace endurance_driver {
namespace protocol {
namespace copley {

constexpr std::uint16_t kRegDesiredState = 0x24;
constexpr std::uint16_t kRegMotorPosition = 0x32;  // [counts]
constexpr std::uint16_t kRegActualCurrent = 0x38;  // [0.01 A]
constexpr std::uint16_t kRegEventStatus = 0xA0;
constexpr std::uint16_t kRegLatchedFaults = 0xA4;
constexpr std::uint16_t kRegTrajectoryPosition = 0xCA;     // [counts]
constexpr std::uint16_t kRegProgrammedVelocity = 0x2F;     // [0.1 counts/s]
constexpr std::uint16_t kRegProfileType = 0xC8;            // 0 = absolute trapezoidal move
constexpr std::uint16_t kRegTrajectoryMaxVelocity = 0xCB;  // [0.1 counts/s]
constexpr std::uint16_t kRegTrajectoryMaxAccel = 0xCC;     // [10 counts/s^2]
constexpr std::uint16_t kRegTrajectoryMaxDecel = 0xCD;     // [10 counts/s^2]
constexpr std::int64_t kStateDisabled = 0;                 // desired state 0x24 values
constexpr std::int64_t kStateVelocity = 11;                // velocity loop, programmed velocity
constexpr std::int64_t kStatePosition = 21;                // position loop, trajectory generator
constexpr double kCurrentAmpsPerUnit = 0.01;               // [A] per register unit

struct Command {
  enum class Type { kGet, kSet, kTrajectory };
  Type type = Type::kGet;
  int node = -1;           ///< CAN node id for multi-axis forwarding; -1 = the addressed drive
  std::uint16_t reg = 0;   ///< for get/set
  std::int64_t value = 0;  ///< for set / trajectory
};

struct Reply {
  enum class Type { kValue, kOk, kError };
  Type type = Type::kOk;
  std::int64_t value = 0;    ///< for kValue
  int error_code = 0;        ///< for kError
  bool has_command = false;  ///< true when paired with a sent command
  Command command;           ///< the command this answers
};

/// Drive state accumulated from replies to get commands.
struct DriveState {
  bool has_position = false;
  std::int64_t position_counts = 0;  ///< [counts]
  bool has_current = false;
  double current = 0.0;  ///< [A]
  bool has_status = false;
  std::uint32_t event_status = 0;
  bool has_faults = false;
  std::uint32_t latched_faults = 0;
  /// Updates from one paired reply; false when the reply is not for a known register.
  bool apply(const Reply& reply);
};

class CopleyParser {
 public:
  /// Records a command just sent, so the next reply can be paired with it.
  void expect(const Command& command);
  void feed(const std::uint8_t* data, std::size_t n, std::vector<Reply>& out);
  void finish() { framer_.finish(stats_); }
  const ParserStats& stats() const { return stats_; }
  std::size_t pending() const { return pending_.size(); }
  /// Replies received with no command outstanding.
  std::uint64_t unsolicited() const { return unsolicited_; }
  /// Drops outstanding commands (e.g. after a reply timeout); returns how many.
  std::size_t clearPending();

  /// Parses one reply line (without CR/LF).
  static std::optional<Reply> parseReply(std::string_view line);
  /// Parses one command line (without CR), for the emulator side.
  static std::optional<Command> parseCommand(std::string_view line);

 private:
  LineFramer framer_{'\0', 64};
  ParserStats stats_;
  std::deque<Command> pending_;
  std::uint64_t unsolicited_ = 0;
};

/// "g r0x32\r" and friends.
std::string encodeCommand(const Command& command);
/// "v 123\r", "ok\r", "e 3\r".
std::string encodeReply(const Reply& reply);
Command getCommand(std::uint16_t reg, int node = -1);
Command setCommand(std::uint16_t reg, std::int64_t value, int node = -1);
Command trajectoryCommand(std::int64_t value, int node = -1);

}  // namespace copley
}  // namespace protocol
}  // namespace endurance_driver
