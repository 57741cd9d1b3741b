# Camera, light and light-space fitting maths. Pure CPU maths: no GPU, no windowing.
add_library(shadowlab_view STATIC
    camera.cpp
    view_math.cpp
    camera_controls.cpp
    light_space.cpp
)
target_include_directories(shadowlab_view PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(shadowlab_view PUBLIC cxx_std_20)
# glm::glm is an imported target, so its headers are SYSTEM (warnings stay ours only).
target_link_libraries(shadowlab_view PUBLIC glm::glm)
