#include "apps/shadowlab/default_scene.h"

#include "framework/scene/procedural.h"

namespace shadowlab::app {

scene::Scene makeDefaultScene() {
    scene::ProceduralParams params;
    params.seed = 1;
    scene::Scene s = scene::groundWithBoxes(params);
    s.name = "default (ground with boxes)";
    return s;
}

}  // namespace shadowlab::app
