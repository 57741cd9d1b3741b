#pragma once
// One validated lavapipe (or GPU) device per test executable. Every test checks afterwards that
// the validation layer reported no error.

#include <memory>

#include <gtest/gtest.h>

#include "framework/gpu/device.h"

namespace shadowlab::test {

gpu::Device& testDevice();

// Fails the current test when validation errors appeared during it, printing them.
class GpuTest : public ::testing::Test {
  protected:
    void SetUp() override { testDevice().clearValidationMessages(); }
    void TearDown() override {
        auto& d = testDevice();
        EXPECT_EQ(d.validationErrors(), 0u) << [&] {
            std::string all;
            for (const auto& m : d.validationMessages()) all += m + "\n";
            return all;
        }();
    }
    gpu::Device& device() { return testDevice(); }
};

}  // namespace shadowlab::test
