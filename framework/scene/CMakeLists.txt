# shadowlab_scene: scene model, glTF/OBJ loading with validation, scene description files,
# procedural generators, spatial sorting, camera framing. Header-only use of framework/view.
add_library(shadowlab_scene STATIC
    alpha_surface.cpp
    animation.cpp
    color_texture.cpp
    framing.cpp
    model_stage.cpp
    gltf_accessor.cpp
    gltf_document.cpp
    gltf_loader.cpp
    load.cpp
    mesh_validation.cpp
    obj_loader.cpp
    path_safety.cpp
    procedural.cpp
    procedural_foliage.cpp
    procedural_geometry.cpp
    scene.cpp
    scene_file.cpp
    spatial_sort.cpp
)
target_include_directories(shadowlab_scene PUBLIC ${PROJECT_SOURCE_DIR})
# Third-party headers as SYSTEM so that -Wall -Wextra stays about our code. tinygltf includes
# <stb_image.h>, which Debian installs in /usr/include/stb.
target_include_directories(shadowlab_scene SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(shadowlab_scene PUBLIC glm::glm nlohmann_json::nlohmann_json
    PRIVATE tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer)
