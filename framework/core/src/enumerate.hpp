// fw::core's one helper for Vulkan's two-call enumerations (vkEnumerate*, vkGet*...: the count,
// then the data), used by context.cpp, window_target.cpp and pass_timer.cpp.
#pragma once

#include <cstdint>
#include <type_traits>
#include <vector>

#include "fw/core/handle.hpp"

namespace fw::core {

/// The items of a two-call enumeration: `call(count, data)` first without data for the count, then
/// to fill; a VkResult it returns is checked (fw::Error naming `what`).
template <class T, class Call>
std::vector<T> enumerate(const char* what, Call call) {
  std::uint32_t count = 0;
  auto step = [&](T* data) {
    if constexpr (std::is_void_v<decltype(call(&count, data))>) {
      call(&count, data);
    } else {
      check(call(&count, data), what);
    }
  };
  step(nullptr);
  std::vector<T> items(count);
  step(items.data());
  items.resize(count);
  return items;
}

}  // namespace fw::core
