#include "fw/core/pass_timer.hpp"

#include <vector>

#include "enumerate.hpp"
#include "fw/base/error.hpp"

namespace fw::core {

PassTimer::PassTimer(const Context& context, std::uint32_t maxMarks)
    : context_(context), capacity_(maxMarks + 1), nanosecondsPerTick_(context.properties().limits.timestampPeriod) {
  const std::vector<VkQueueFamilyProperties> families = enumerate<VkQueueFamilyProperties>(
      "vkGetPhysicalDeviceQueueFamilyProperties", [&](std::uint32_t* n, VkQueueFamilyProperties* p) {
        vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), n, p);
      });
  const std::uint32_t bits = families.at(context.graphicsQueueFamily()).timestampValidBits;
  if (bits == 0) throw Error("PassTimer: the graphics queue of " + context.deviceName() + " has no timestamps");
  validMask_ = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;

  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = capacity_;
  VkQueryPool pool = VK_NULL_HANDLE;
  check(vkCreateQueryPool(context.device(), &info, nullptr, &pool), "vkCreateQueryPool");
  pool_ = DeviceHandle<VkQueryPool>(context.device(), pool, vkDestroyQueryPool);
}

void PassTimer::begin(VkCommandBuffer cmd) {
  names_.clear();
  vkCmdResetQueryPool(cmd, pool_.get(), 0, capacity_);
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(), 0);
}

void PassTimer::mark(VkCommandBuffer cmd, std::string_view pass) {
  if (names_.size() + 1 >= capacity_)
    throw Error("PassTimer: more than " + std::to_string(capacity_ - 1) + " marks in one frame");
  names_.emplace_back(pass);
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(),
                      static_cast<std::uint32_t>(names_.size()));
}

std::vector<PassTime> PassTimer::read() const {
  const auto count = static_cast<std::uint32_t>(names_.size() + 1);
  std::vector<std::uint64_t> ticks(count);
  check(vkGetQueryPoolResults(context_.device(), pool_.get(), 0, count, ticks.size() * sizeof(std::uint64_t),
                              ticks.data(), sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
  std::vector<PassTime> out;
  out.reserve(names_.size());
  for (std::size_t i = 0; i < names_.size(); ++i) {
    // Masked difference: correct across one wrap of a counter narrower than 64 bits.
    const std::uint64_t delta = (ticks[i + 1] - ticks[i]) & validMask_;
    out.push_back({names_[i], static_cast<double>(delta) * nanosecondsPerTick_ * 1e-6});
  }
  return out;
}

}  // namespace fw::core
