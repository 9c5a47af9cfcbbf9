#pragma once
/// @file
/// @brief One-line text renderings of messages, e.g. `request ego->t3 #2 lane 2 gap 48.20 m at 12.300 s`, and a
/// total order on messages used wherever the order of a set of messages reaches an output (lockstep inboxes, traces).

#include <string>

#include "row/protocol/messages.hpp"

namespace row {

/// @return a readable line with every field; deterministic (fixed decimals). Allocates.
std::string to_text(const Message& m);

/// A strict weak order: by topic, then sender, then every field. Two messages equal under it are identical.
bool canonical_less(const Message& a, const Message& b);

}  // namespace row
