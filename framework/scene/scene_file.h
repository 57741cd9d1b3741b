#pragma once
// Scene description files (.json): models, procedural objects, camera, lights, animation.
//
// FORMAT. Every key is optional unless marked (required); unknown keys at any level are errors
// naming the key and the file. Vectors are JSON arrays of numbers; angles are in degrees;
// positions are world coordinates in metres, +Y up.
//
//   {
//     "name": "string",                  scene name (default: the file's stem)
//     "origin": [x, y, z],               world position of the local (0,0,0) that mesh positions
//                                        are stored relative to (Scene::origin); use it for
//                                        scenes far from the world origin. Default [0,0,0].
//     "alpha": "test",                   test: MASK and BLEND materials are alpha-tested (scene.h's
//                                        AlphaMode); opaque: every material is opaque (what the
//                                        alpha tests cost, measured on the same scene)
//     "ground": false,                   true: a ground plane under the bounds of everything
//                                        below (model_stage.h's groundPlane; what a bare model
//                                        gets by default), added when the scene is set up, so
//                                        that --ground off can leave it out
//     "models": [                        model files, loaded with loadModel()
//       { "path": "string",              (required) .gltf/.glb/.obj, relative to this file
//         "name": "string",              for animation.movingObject
//         "transform": TRANSFORM,
//         "blend": "mask" }              mask: BLEND alpha-tested at 0.5; opaque: BLEND opaque
//     ],
//     "procedural": [                    generated objects (procedural.h)
//       { "type": "string",              (required) groundWithBoxes | hairball | grassField |
//                                        wires | hedge | chainLinkFence | checkerCard
//         "name": "string",
//         "seed": 1,                     unsigned integer
//         "triangles": 100000,           triangle budget (0: the generator's default)
//         "size": 40,                    ground side / hairball diameter / hedge or fence length /
//                                        card side (0: default)
//         "count": 20,                   boxes / shrubs / fence panels / checker squares per side
//                                        (0: default)
//         "thickness": 0.005,            tube / blade / wire radius, stem radius, chain-link wire
//                                        width (0: default)
//         "transform": TRANSFORM }
//     ],
//     "camera": CAMERA,                  default: frameCamera() at run time
//     "lights": [                        default: defaultSun()
//       { "type": "directional",         (required) directional | spot
//         "direction": [x, y, z],        (required) direction the light travels, non-zero
//         "position": [x, y, z],         (required for spot) world position
//         "coneAngle": 30,               spot only: cone half-angle in degrees, in (0, 90)
//         "color": [1, 1, 1],            linear RGB
//         "intensity": 3 }
//     ],
//     "animation": {
//       "cameraPath": [CAMERA, ...],     key frames, one per second, looped
//       "lightRotationSpeed": 10,        degrees per second about world +Y
//       "movingObject": {
//         "object": "string",            (required) name of a models/procedural entry
//         "axis": [x, y, z] }            (required) metres per second (sin-modulated, period 4 s)
//     }
//   }
//
//   TRANSFORM: world = translate * rotate * scale * model, either
//     { "translate": [x, y, z],
//       "rotate": { "axis": [x, y, z], "degrees": d }  or  { "quaternion": [x, y, z, w] },
//       "scale": s  or  [sx, sy, sz] }
//   or { "matrix": [16 numbers] }        column-major 4x4 (as glTF), not combined with the above.
//
//   CAMERA: { "position": [x, y, z],     (required)
//             "target": [x, y, z]  or  "forward": [x, y, z],   (one of them required)
//             "up": [0, 1, 0],           made orthogonal to forward; must not be parallel to it
//             "fovY": 45,                vertical field of view in degrees, in (0, 180)
//             "near": 0.05, "far": 500 } clip planes in metres, 0 < near < far
//
// A description must produce at least one triangle.

#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "framework/scene/load.h"
#include "framework/scene/scene.h"

namespace shadowlab::scene {

// Loads a scene description file. Throws SceneError naming the file for malformed JSON, unknown
// keys, wrong types or values, and for any refusal of the models it references.
Scene loadSceneFile(const std::filesystem::path& file, const LoadOptions& options = {});

// The same from already-parsed JSON; relative model paths are resolved against `baseDir` and
// errors name `file`.
Scene parseSceneDescription(const nlohmann::json& root, const std::filesystem::path& file,
                            const std::filesystem::path& baseDir, const LoadOptions& options = {});

}  // namespace shadowlab::scene
