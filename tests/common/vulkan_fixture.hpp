// The Vulkan set-up every GPU test shares: a Context with the Khronos validation layer on, and a
// GoogleTest fixture that owns one and fails the test on any validation message.
//
//   class MyGpuTest : public test_vulkan::ValidatedContextTest {};
//   TEST_F(MyGpuTest, Something) { core::Buffer b(*context, ...); }
//
// Link target test_vulkan (tests/common/CMakeLists.txt); it brings fw_core and GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>

#include "fw/core/context.hpp"

namespace test_vulkan {

/// Context options with the validation layer on (CTest also sets TESTBED_VALIDATION=1) and, when
/// `deviceName` is non-empty, the device whose name contains it.
[[nodiscard]] inline fw::core::ContextOptions validatedOptions(std::string deviceName = {}) {
  fw::core::ContextOptions options;
  options.validation = true;
  options.deviceName = std::move(deviceName);
  return options;
}

/// A fixture owning `context`, created with validation on (the test fails at once when the layer is
/// missing) and, after the test, idle and checked: any validation message fails the test.
class ValidatedContextTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fw::core::ContextOptions options = validatedOptions();
    options.applicationName = ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
    context = std::make_unique<fw::core::Context>(options);
    ASSERT_TRUE(context->validationEnabled()) << "these tests need the Khronos validation layer";
  }
  void TearDown() override {
    if (!context) return;  // SetUp failed (no device): already reported
    context->waitIdle();
    EXPECT_EQ(context->validationMessageCount(), 0u) << "validation messages were printed above";
  }

  /// The test's device context (null only when SetUp failed).
  std::unique_ptr<fw::core::Context> context;
};

}  // namespace test_vulkan
