// The pane's reference is keyed by everything it depends on, compared whole: changing any
// camera or light field (a spot's cone angle, the camera's field of view) makes the pane trace
// the reference again, where the text key it replaced kept the old cone's reference.

#include <gtest/gtest.h>

#include "apps/viewer/pane.h"

namespace shadowlab::viewer {

TEST(ReferenceKey, EveryCameraAndLightFieldCounts) {
    view::Camera camera;
    view::Light spot;
    spot.type = view::LightType::Spot;
    const render::FrameView base = render::FrameView::make(camera, spot, {}, 64, 32);
    const ReferenceKey key = referenceKeyOf(base, 1);
    EXPECT_EQ(referenceKeyOf(base, 1), key);
    EXPECT_NE(referenceKeyOf(base, 32), key);

    auto changed = [&](auto edit) {
        render::FrameView v = base;
        edit(v);
        return !(referenceKeyOf(v, 1) == key);
    };
    EXPECT_TRUE(changed([](render::FrameView& v) { v.light.coneAngle += 0.1f; }));
    EXPECT_TRUE(changed([](render::FrameView& v) { v.light.type = view::LightType::Directional; }));
    EXPECT_TRUE(changed([](render::FrameView& v) { v.light.position.x += 1.0; }));
    EXPECT_TRUE(changed([](render::FrameView& v) { v.light.direction.x += 0.1f; }));
    EXPECT_TRUE(changed([](render::FrameView& v) { v.camera.fovY += 0.1f; }));
    EXPECT_TRUE(changed([](render::FrameView& v) { v.camera.nearPlane *= 2.0f; }));
    EXPECT_TRUE(changed([](render::FrameView& v) { v.camera.up.x += 0.1f; }));
    EXPECT_TRUE(changed([](render::FrameView& v) { v.width = 65; }));
}

}  // namespace shadowlab::viewer
