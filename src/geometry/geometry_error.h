// Thrown by geometry builders for input that cannot make a container; `key` names the
// scenario key at fault (e.g. "container.vertices") so the caller can point at it.
#pragma once

#include <stdexcept>
#include <string>

namespace packsim {

struct GeometryError : std::runtime_error {
  GeometryError(std::string key_, const std::string& message)
      : std::runtime_error(message), key(std::move(key_)) {}
  std::string key;
};

}  // namespace packsim
