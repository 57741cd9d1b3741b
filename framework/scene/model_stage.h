#pragma once
// The stage a bare model gets (a .gltf/.glb/.obj given as the scene, with no camera or light of
// its own): a ground plane under it to receive its shadow, a camera framing it tightly and a sun
// from the side, so that shadows fall sideways in view rather than behind the model. One set of
// defaults for every command, the viewer and the report (apps/shadowlab/scene_setup.h applies
// them). Scene files keep frameCamera()/defaultSun() (framing.h) unless they give their own.

#include <optional>
#include <string>

#include "framework/scene/scene.h"
#include "framework/view/camera.h"
#include "framework/view/light.h"

namespace shadowlab::scene {

// The default sun: this far above the horizon, and its horizontal travel direction this far (in
// azimuth, counter-clockwise seen from above) from the camera's horizontal forward, so that
// shadows fall sideways and a little towards the camera (cos 105 < 0), never hidden behind it.
constexpr float kStageSunElevationDeg = 35.0f;
constexpr float kStageSunAzimuthDeg = 105.0f;
// Of the limiting field of view (the narrower, after the aspect), the share the model spans.
constexpr float kStageFill = 0.9f;
// The ground sits this share of the model's largest extent below its lowest point: a visible
// contact, without z-fighting where the model has a floor of its own at its lowest point.
constexpr float kGroundDrop = 1e-3f;
// The ground's colour (linear), a mid grey that reads both lit and in shadow.
constexpr float kGroundAlbedo = 0.55f;

// Whether a ground plane is added: the scene's default (on for a bare model, a scene file's
// "ground" key, off for the built-in scene), or forced on or off (--ground on|off).
enum class GroundChoice { SceneDefault, On, Off };

// "on"/"off" and the other boolean spellings (shadow::parseBoolText's: true/false, yes/no,
// 1/0); nothing for anything else.
std::optional<GroundChoice> parseGroundChoice(const std::string& text);

// A camera looking from the raised diagonal of frameCamera() whose frustum holds every vertex of
// `scene`, centred on them, spanning kStageFill of the limiting field of view (the tightest
// such frustum: solved exactly per axis). `aspect` is width / height. Near and far hug the
// scene's bounds (a ground included, however large). An empty scene gives the default camera.
view::Camera frameModel(const Scene& scene, float aspect);

// Near and far planes for `camera` that hold scene's bounds (its ground included): far past the
// farthest corner; near no farther than it was and than half the eye's height over the bounds'
// floor, so a ground reaching under the camera is not clipped.
void fitClipPlanes(view::Camera& camera, const Scene& scene);

// The side sun for a camera: directional, kStageSunElevationDeg up, kStageSunAzimuthDeg from
// the camera's horizontal forward (a camera looking straight down counts as looking along -Z).
view::Light sideSun(const view::Camera& camera);

// A horizontal square-cornered plane (two triangles, normal +Y) kGroundDrop below `model`,
// covering its x/z extent grown on every side by the reach of a shadow of its height at
// kStageSunElevationDeg (height / tan(elevation)): the whole shadow for any sun azimuth.
Mesh groundPlane(const Bounds& model);

// Appends groundPlane(scene.bounds()) with its own opaque material ("ground"). A scene without
// triangles is left as it is.
void addGround(Scene& scene);

// The whole stage for a bare model: the camera (framed on the model alone), the ground when
// `ground` is not Off, and the side sun, stored in scene.camera and scene.lights.
void stageModel(Scene& scene, float aspect, GroundChoice ground);

}  // namespace shadowlab::scene
