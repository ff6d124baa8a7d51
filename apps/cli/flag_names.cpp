#include "apps/cli/flag_names.hpp"

namespace whip::cli {

std::string name_flag(const std::string& message, const FlagNames& flags) {
  for (const auto& [quantity, flag] : flags) {
    if (message.compare(0, quantity.size(), quantity) != 0) continue;
    const char next = message.size() > quantity.size() ? message[quantity.size()] : ' ';
    if (next == ' ' || next == ':') return flag + message.substr(quantity.size());
  }
  return message;
}

}  // namespace whip::cli
