// A GoogleTest fixture for the tests that use the Vulkan device: a fw::core::Context with the
// Khronos validation layer on (the test is skipped into a failure if the layer is missing), and a
// failure at the end of the test if the layer printed any message (DESIGN.md: zero validation
// messages everywhere).
//
//   class MyTests : public test_vulkan::ValidatedContext {};
//   TEST_F(MyTests, Something) { ... *context ... }
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "fw/core/context.hpp"

namespace test_vulkan {

class ValidatedContext : public ::testing::Test {
 protected:
  void SetUp() override {
    fw::core::ContextOptions options;
    options.applicationName = ::testing::UnitTest::GetInstance()->current_test_suite()->name();
    options.validation = true;
    context = std::make_unique<fw::core::Context>(options);
    ASSERT_TRUE(context->validationEnabled()) << "these tests need the Khronos validation layer";
  }
  void TearDown() override {
    if (!context) return;
    context->waitIdle();
    EXPECT_EQ(context->validationMessageCount(), 0u) << "validation messages were printed above";
  }
  std::unique_ptr<fw::core::Context> context;  ///< the device every test of the fixture uses
};

}  // namespace test_vulkan
