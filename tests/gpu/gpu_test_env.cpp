#include "tests/gpu/gpu_test_env.h"

#include <cstdlib>

namespace shadowlab::test {

gpu::Device& testDevice() {
    // Validation is always on in tests; SHADOWLAB_TEST_DEVICE picks a device by name.
    static std::unique_ptr<gpu::Device> device = [] {
        const char* name = std::getenv("SHADOWLAB_TEST_DEVICE");
        return std::make_unique<gpu::Device>(gpu::DeviceOptions{true, name ? name : ""});
    }();
    return *device;
}

}  // namespace shadowlab::test
