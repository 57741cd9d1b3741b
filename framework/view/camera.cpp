#include "framework/view/camera.h"

#include "framework/view/view_math.h"

namespace shadowlab::view {

glm::mat4 Camera::viewRotation() const {
    // Rotation only: the camera sits at the origin of camera-relative space.
    return viewMatrixFromFrame(cameraFrame(forward, up));
}

glm::mat4 Camera::projection(float aspect) const {
    return perspectiveVulkan(fovY, aspect, nearPlane, farPlane);
}

glm::vec3 Camera::toCameraRelative(const glm::dvec3& world) const {
    // The subtraction happens in double, so it is exact to ~1e-16 of the world magnitude; only
    // the (small) difference is rounded to float.
    return glm::vec3(world - position);
}

}  // namespace shadowlab::view
