#include "endurance_driver/protocol/copley.h"

#include "endurance_driver/protocol/ascii_util.h"

namespace endurance_driver {
namespace protocol {
namespace copley {

namespace {

std::optional<std::uint16_t> parseRegister(std::string_view s) {
  if (s.size() < 4 || s.size() > 7 || s.substr(0, 3) != "r0x") {
    return std::nullopt;
  }
  const auto v = parseUnsigned(s.substr(3), 16);
  if (!v || *v > 0xFFFF) {
    return std::nullopt;
  }
  return static_cast<std::uint16_t>(*v);
}

std::string hexRegister(std::uint16_t reg) {
  static const char* kDigits = "0123456789abcdef";
  std::string out;
  do {
    out.insert(out.begin(), kDigits[reg & 0xF]);
    reg = static_cast<std::uint16_t>(reg >> 4);
  } while (reg != 0);
  if (out.size() < 2) {
    out.insert(out.begin(), '0');
  }
  return "r0x" + out;
}

}  // namespace

bool DriveState::apply(const Reply& r) {
  if (!r.has_command || r.type != Reply::Type::kValue || r.command.type != Command::Type::kGet) {
    return false;
  }
  switch (r.command.reg) {
    case kRegMotorPosition:
      position_counts = r.value;
      has_position = true;
      return true;
    case kRegActualCurrent:
      current = static_cast<double>(r.value) * kCurrentAmpsPerUnit;
      has_current = true;
      return true;
    case kRegEventStatus:
      event_status = static_cast<std::uint32_t>(r.value);
      has_status = true;
      return true;
    case kRegLatchedFaults:
      latched_faults = static_cast<std::uint32_t>(r.value);
      has_faults = true;
      return true;
    default:
      return false;
  }
}

void CopleyParser::expect(const Command& command) {
  pending_.push_back(command);
  // A drive that never answers must not grow the queue without bound.
  while (pending_.size() > 64) {
    pending_.pop_front();
  }
}

std::size_t CopleyParser::clearPending() {
  const std::size_t n = pending_.size();
  pending_.clear();
  return n;
}

std::optional<Reply> CopleyParser::parseReply(std::string_view line) {
  line = trim(line);
  Reply r;
  if (line == "ok") {
    r.type = Reply::Type::kOk;
    return r;
  }
  if (line.size() < 3 || line[1] != ' ') {
    return std::nullopt;
  }
  const std::string_view arg = line.substr(2);
  if (line[0] == 'v') {
    const auto v = parseInt(arg);
    if (!v) {
      return std::nullopt;
    }
    r.type = Reply::Type::kValue;
    r.value = *v;
    return r;
  }
  if (line[0] == 'e') {
    const auto v = parseUnsigned(arg, 10);
    if (!v || *v > 9999) {
      return std::nullopt;
    }
    r.type = Reply::Type::kError;
    r.error_code = static_cast<int>(*v);
    return r;
  }
  return std::nullopt;
}

std::optional<Command> CopleyParser::parseCommand(std::string_view line) {
  auto f = splitWhitespace(line);
  Command c;
  if (!f.empty() && f[0].size() <= 3 && f[0][0] >= '0' && f[0][0] <= '9') {
    const auto node = parseUnsigned(f[0], 10);
    if (!node || *node > 127) {
      return std::nullopt;
    }
    c.node = static_cast<int>(*node);
    f.erase(f.begin());
  }
  if (f.empty()) {
    return std::nullopt;
  }
  if (f[0] == "g" && f.size() == 2) {
    const auto reg = parseRegister(f[1]);
    if (!reg) {
      return std::nullopt;
    }
    c.type = Command::Type::kGet;
    c.reg = *reg;
    return c;
  }
  if (f[0] == "s" && f.size() == 3) {
    const auto reg = parseRegister(f[1]);
    const auto v = parseInt(f[2]);
    if (!reg || !v) {
      return std::nullopt;
    }
    c.type = Command::Type::kSet;
    c.reg = *reg;
    c.value = *v;
    return c;
  }
  if (f[0] == "t" && f.size() == 2) {
    const auto v = parseInt(f[1]);
    if (!v) {
      return std::nullopt;
    }
    c.type = Command::Type::kTrajectory;
    c.value = *v;
    return c;
  }
  return std::nullopt;
}

void CopleyParser::feed(const std::uint8_t* data, std::size_t n, std::vector<Reply>& out) {
  framer_.feed(data, n, stats_, [this, &out](std::string_view line) {
    std::optional<Reply> r;
    // Garbage glued before a reply on the same line (or a lost CR merging two lines): take the
    // shortest printable suffix that is a whole reply, i.e. the last reply on the line.
    for (std::size_t k = line.size() >= 2 ? line.size() - 2 : 0; !r; --k) {
      const std::string_view tail = line.substr(k);
      if ((tail[0] == 'v' || tail[0] == 'e' || tail[0] == 'o') && isPrintableAscii(tail)) {
        r = parseReply(tail);
        if (r && k > 0) {
          ++stats_.resyncs;
          stats_.bytes_discarded += k;
        }
      }
      if (k == 0) {
        break;
      }
    }
    if (!r) {
      ++stats_.malformed;
      stats_.bytes_discarded += line.size();
      // A reply was lost: the oldest outstanding command will not be answered.
      if (!pending_.empty()) {
        pending_.pop_front();
      }
      return;
    }
    if (!pending_.empty()) {
      r->has_command = true;
      r->command = pending_.front();
      pending_.pop_front();
    } else {
      ++unsolicited_;
    }
    ++stats_.frames_ok;
    out.push_back(*r);
  });
}

std::string encodeCommand(const Command& c) {
  std::string out = c.node >= 0 ? std::to_string(c.node) + " " : std::string();
  switch (c.type) {
    case Command::Type::kGet:
      out += "g " + hexRegister(c.reg);
      break;
    case Command::Type::kSet:
      out += "s " + hexRegister(c.reg) + " " + std::to_string(c.value);
      break;
    case Command::Type::kTrajectory:
      out += "t " + std::to_string(c.value);
      break;
  }
  return out + "\r";
}

std::string encodeReply(const Reply& r) {
  switch (r.type) {
    case Reply::Type::kValue:
      return "v " + std::to_string(r.value) + "\r";
    case Reply::Type::kOk:
      return "ok\r";
    case Reply::Type::kError:
      return "e " + std::to_string(r.error_code) + "\r";
  }
  return "ok\r";
}

Command getCommand(std::uint16_t reg, int node) {
  Command c;
  c.type = Command::Type::kGet;
  c.reg = reg;
  c.node = node;
  return c;
}

Command setCommand(std::uint16_t reg, std::int64_t value, int node) {
  Command c;
  c.type = Command::Type::kSet;
  c.reg = reg;
  c.value = value;
  c.node = node;
  return c;
}

Command trajectoryCommand(std::int64_t value, int node) {
  Command c;
  c.type = Command::Type::kTrajectory;
  c.value = value;
  c.node = node;
  return c;
}

}  // namespace copley
}  // namespace protocol
}  // namespace endurance_driver
