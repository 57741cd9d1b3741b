// The typed handles: what converts to what and which calls accept which handle, checked at
// compile time (a failing static_assert fails the build), plus the run-time behaviour they keep.

#include <concepts>
#include <type_traits>
#include <utility>

#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

// Typed -> untyped is implicit; untyped -> typed and image <-> buffer are not even explicit.
static_assert(std::is_convertible_v<ImageHandle, Handle>);
static_assert(std::is_convertible_v<BufferHandle, Handle>);
static_assert(!std::is_convertible_v<Handle, ImageHandle>);
static_assert(!std::is_convertible_v<Handle, BufferHandle>);
static_assert(!std::is_constructible_v<ImageHandle, Handle>);
static_assert(!std::is_constructible_v<BufferHandle, Handle>);
static_assert(!std::is_convertible_v<ImageHandle, BufferHandle>);
static_assert(!std::is_convertible_v<BufferHandle, ImageHandle>);
static_assert(!std::is_constructible_v<ImageHandle, BufferHandle>);
static_assert(!std::is_constructible_v<BufferHandle, ImageHandle>);
static_assert(!std::is_assignable_v<ImageHandle&, BufferHandle>);
static_assert(!std::is_assignable_v<BufferHandle&, Handle>);
static_assert(ImageHandle::kType == ResourceType::Image);
static_assert(BufferHandle::kType == ResourceType::Buffer);
// Same layout as Handle: passing one by value costs the same as before.
static_assert(sizeof(ImageHandle) == sizeof(Handle) && sizeof(BufferHandle) == sizeof(Handle));

// Comparing with the untyped form is fine (introspection), image with buffer is deleted.
template <typename A, typename B>
concept Comparable = requires(A a, B b) {
    a == b;
};
static_assert(Comparable<ImageHandle, Handle> && Comparable<Handle, BufferHandle>);
static_assert(Comparable<ImageHandle, ImageHandle> && Comparable<BufferHandle, BufferHandle>);
static_assert(!Comparable<ImageHandle, BufferHandle> && !Comparable<BufferHandle, ImageHandle>);

// The usages each type supports (the table UsageFor checks a constant against at compile time;
// that a rejected one does not compile is usage_compile_check.cpp's, since a failed immediate
// invocation is an error, not a false requires-expression).
static_assert(supportsUsage(ResourceType::Image, Usage::Sampled) &&
              supportsUsage(ResourceType::Image, Usage::ColorAttachment) &&
              supportsUsage(ResourceType::Image, Usage::DepthAttachment) &&
              !supportsUsage(ResourceType::Image, Usage::Uniform) &&
              !supportsUsage(ResourceType::Image, Usage::Vertex) &&
              !supportsUsage(ResourceType::Image, Usage::Index) &&
              !supportsUsage(ResourceType::Image, Usage::Indirect));
static_assert(!supportsUsage(ResourceType::Buffer, Usage::Sampled) &&
              !supportsUsage(ResourceType::Buffer, Usage::ColorAttachment) &&
              !supportsUsage(ResourceType::Buffer, Usage::DepthAttachment) &&
              supportsUsage(ResourceType::Buffer, Usage::Uniform) &&
              supportsUsage(ResourceType::Buffer, Usage::Indirect));
static_assert(supportsUsage(ResourceType::Image, Usage::Storage) &&
              supportsUsage(ResourceType::Buffer, Usage::Storage) &&
              supportsUsage(ResourceType::Image, Usage::TransferSrc) &&
              supportsUsage(ResourceType::Buffer, Usage::TransferDst));
static_assert(ImageUsage(Usage::Sampled).value() == Usage::Sampled);
static_assert(BufferUsage(Usage::Indirect).value() == Usage::Indirect);
// dynamic() does not check, so that the graph can (and report the pass and resource).
static_assert(BufferUsage::dynamic(Usage::Sampled).value() == Usage::Sampled);
static_assert(std::is_convertible_v<Usage, ImageUsage> &&
              std::is_convertible_v<Usage, BufferUsage>);
static_assert(!std::is_convertible_v<ImageUsage, BufferUsage>);

// The creators return the typed handle of their resource.
static_assert(
    std::same_as<decltype(std::declval<RenderGraph&>().createImage("", {})), ImageHandle>);
static_assert(
    std::same_as<decltype(std::declval<RenderGraph&>().createBuffer("", {})), BufferHandle>);
static_assert(
    std::same_as<decltype(std::declval<RenderGraph&>().importImage("", {}, {})), ImageHandle>);
static_assert(
    std::same_as<decltype(std::declval<RenderGraph&>().importBuffer("", {}, {})), BufferHandle>);

// read and write keep the handle's type and take no untyped handle.
template <typename H>
concept Readable = requires(PassBuilder& b, H h) {
    { b.read(h, Usage::Storage) } -> std::same_as<H>;
};
template <typename H>
concept Writable = requires(PassBuilder& b, H h) {
    { b.write(h, Usage::Storage) } -> std::same_as<H>;
    { b.write(h, Usage::Storage, Contents::Discard) } -> std::same_as<H>;
};
static_assert(Readable<ImageHandle> && Readable<BufferHandle> && !Readable<Handle>);
static_assert(Writable<ImageHandle> && Writable<BufferHandle> && !Writable<Handle>);

// PassContext: image accessors take only ImageHandle, buffer accessors only BufferHandle. One
// concept per accessor, so that one left accepting the other type would be caught.
template <typename H>
concept HasImage = requires(const PassContext& c, H h) {
    c.image(h);
};
template <typename H>
concept HasImageView = requires(const PassContext& c, H h) {
    c.imageView(h);
};
template <typename H>
concept HasImageLayerView = requires(const PassContext& c, H h) {
    c.imageLayerView(h, 0u);
};
template <typename H>
concept HasImageDesc = requires(const PassContext& c, H h) {
    c.imageDesc(h);
};
template <typename H>
concept HasBuffer = requires(const PassContext& c, H h) {
    c.buffer(h);
};
template <typename H>
concept HasBufferDesc = requires(const PassContext& c, H h) {
    c.bufferDesc(h);
};
template <typename H>
concept ImageAccess = HasImage<H> && HasImageView<H> && HasImageLayerView<H> && HasImageDesc<H>;
template <typename H>
concept NoImageAccess =
    !HasImage<H> && !HasImageView<H> && !HasImageLayerView<H> && !HasImageDesc<H>;
template <typename H>
concept BufferAccess = HasBuffer<H> && HasBufferDesc<H>;
template <typename H>
concept NoBufferAccess = !HasBuffer<H> && !HasBufferDesc<H>;
static_assert(ImageAccess<ImageHandle> && NoBufferAccess<ImageHandle>);
static_assert(BufferAccess<BufferHandle> && NoImageAccess<BufferHandle>);
static_assert(NoImageAccess<Handle> && NoBufferAccess<Handle>);

TEST(HandleTypes, ReadAndWriteReturnTheTypedVersions) {
    RenderGraph graph;
    ImageHandle image = graph.createImage("image", colorDesc());
    const BufferHandle buffer = graph.createBuffer("buffer", BufferDesc{64});
    EXPECT_EQ(graph.resourceType(image.resource), ResourceType::Image);
    EXPECT_EQ(graph.resourceType(buffer.resource), ResourceType::Buffer);
    BufferHandle written;
    graph.addPass("producer", PassKind::Compute,
                  [&](PassBuilder& b) {
                      written = b.write(buffer, Usage::Storage, Contents::Discard);
                      image = b.write(image, Usage::Storage, Contents::Discard);
                  },
                  {});
    ImageHandle readBack;
    graph.addPass("consumer", PassKind::Compute,
                  [&](PassBuilder& b) { readBack = b.read(image, Usage::Sampled); }, {});
    EXPECT_EQ(written, (Handle{buffer.resource, 1}));
    EXPECT_EQ(image, (Handle{image.resource, 1}));
    EXPECT_EQ(readBack, image);
    EXPECT_EQ(graph.latest(buffer.resource), written);
    EXPECT_EQ(graph.latest(image.resource), image);
    // PassUse keeps the untyped form: the version read, or for a write the version consumed.
    const std::vector<PassUse>& produced = graph.passUses(0);
    ASSERT_EQ(produced.size(), 2u);
    EXPECT_EQ(produced[0].handle, buffer);
    EXPECT_EQ(produced[1].handle, (Handle{image.resource, 0}));
    ASSERT_EQ(graph.passUses(1).size(), 1u);
    EXPECT_EQ(graph.passUses(1)[0].handle, image);
    EXPECT_FALSE(ImageHandle{}.valid());
    EXPECT_FALSE(BufferHandle{}.valid());
}

TEST(HandleTypes, DynamicUsageIsCheckedWhenThePassIsAdded) {
    RenderGraph graph;
    const BufferHandle buffer = graph.createBuffer("buffer", BufferDesc{64});
    const std::string message = errorOf([&] {
        graph.addPass("user", PassKind::Graphics,
                      [&](PassBuilder& b) { b.read(buffer, BufferUsage::dynamic(Usage::Sampled)); },
                      {});
    });
    EXPECT_THAT(message, ::testing::HasSubstr("pass 'user' uses buffer 'buffer' as Sampled"));
    EXPECT_EQ(graph.passCount(), 0u);
}

}  // namespace
}  // namespace shadowlab::graph::test
