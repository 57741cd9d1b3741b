#pragma once
// The built-in default scene: needs no files, so a fresh checkout always has something to run.

#include "framework/scene/scene.h"

namespace shadowlab::app {

scene::Scene makeDefaultScene();

}  // namespace shadowlab::app
