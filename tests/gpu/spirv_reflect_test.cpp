// Descriptor layouts read from SPIR-V (framework/gpu/spirv_reflect.h): every type the project's
// shaders use, the push block's size, stages merged, and a pipeline that refuses a push the
// shader does not declare or a push-constant size other than the shader's.

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "framework/gpu/pipeline.h"
#include "framework/gpu/spirv_reflect.h"
#include "shaders/fill_comp.h"
#include "shaders/reflect_comp.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::gpu {
namespace {

TEST(SpirvReflect, EveryDescriptorTypeAndThePushBlock) {
    const ShaderInterface s = reflectShader(kReflectCompSpv, VK_SHADER_STAGE_COMPUTE_BIT);
    const std::vector<ReflectedBinding> expected = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
        {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
    };
    EXPECT_EQ(s.bindings, expected);
    EXPECT_EQ(s.pushConstantBytes, 20u);  // vec4 + uint, std430 offsets 0 and 16
}

TEST(SpirvReflect, StagesMergeAndConflictingTypesAreRefused) {
    ShaderInterface vertex{{{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}},
                           16};
    const ShaderInterface fragment{
        {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
         {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}},
        8};
    vertex.merge(fragment);
    ASSERT_EQ(vertex.bindings.size(), 2u);
    EXPECT_EQ(vertex.bindings[0].stages, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
    EXPECT_EQ(vertex.bindings[1].binding, 1u);
    EXPECT_EQ(vertex.pushConstantBytes, 16u);
    const ShaderInterface clash{
        {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_FRAGMENT_BIT}}, 0};
    EXPECT_THROW(vertex.merge(clash), std::logic_error);
}

TEST(SpirvReflect, GarbageIsRefused) {
    const std::vector<uint32_t> garbage = {0x07230203u, 0x00010000u, 1u, 2u, 0u, 99u};
    EXPECT_THROW(reflectShader(garbage, VK_SHADER_STAGE_COMPUTE_BIT), std::logic_error);
    EXPECT_THROW(reflectShader(std::vector<uint32_t>{}, VK_SHADER_STAGE_COMPUTE_BIT),
                 std::logic_error);
}

class SpirvPipelineTest : public test::GpuTest {};

TEST_F(SpirvPipelineTest, APipelineRefusesWhatItsShaderDoesNotDeclare) {
    EXPECT_THROW(createComputePipeline(device(), kFillCompSpv, 4), std::logic_error);  // 8 bytes
    Pipeline p = createComputePipeline(device(), kFillCompSpv, 8);
    // Recording is not needed to refuse: the check runs before the command is written.
    EXPECT_THROW(p.pushBuffer(VK_NULL_HANDLE, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_NULL_HANDLE),
                 std::logic_error);
    EXPECT_THROW(p.pushImage(VK_NULL_HANDLE, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_NULL_HANDLE,
                             VK_IMAGE_LAYOUT_GENERAL),
                 std::logic_error);
}

}  // namespace
}  // namespace shadowlab::gpu
