// fw::Error and VkResult checking shared by every module of the library.
#pragma once

#include <stdexcept>
#include <string>

namespace fw {

/// Every library failure: the message says what went wrong and, where it helps, what to do.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace fw
