// Text from a user's file, made safe to quote in a message: no raw binary and no terminal
// escapes reach the terminal, and a long value is cut.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace packsim {

// `text` with every control character (tab kept) and every byte that is not part of valid
// UTF-8 written as \xNN, cut to `max_chars` code points with "..." when longer.
std::string printable(std::string_view text, std::size_t max_chars = 80);

}  // namespace packsim
