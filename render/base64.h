// Base64 (RFC 4648, with padding), for images embedded in a self-contained HTML page.
#pragma once

#include <string>

namespace packsim::render {

std::string base64_encode(const std::string& bytes);
// Throws std::invalid_argument on a character outside the alphabet or a bad length.
std::string base64_decode(const std::string& text);

}  // namespace packsim::render
