#include "core/camera.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace rt {

namespace {

// The unit vector pointing to the right in the image. The course takes
// direction × (0,0,1): "right" is horizontal, so the picture is never tilted.
// Looking straight up or down that product is (close to) zero and has no
// direction. Then the camera behaves as if it were tilted a tiny bit towards
// +y: the image's right is +x. (Looking down, +y is at the top of the image
// as on a map.) This is the limit of the course's formula for views tending
// to vertical from the +y side, so nothing jumps there; the threshold 1e-9 is
// far below what a pixel can show and far above rounding noise. Below the
// threshold the view may still be a tiny bit off vertical, so the part of x
// along the direction is removed: right stays exactly perpendicular to it.
Vec3 image_right(const Vec3& direction) {
    const Vec3 right = cross(direction, Vec3{0.0, 0.0, 1.0});
    if (norm(right) < 1e-9) return normalize(Vec3{1.0, 0.0, 0.0} - direction.x * direction);
    return normalize(right);
}

}  // namespace

Camera::Camera(const Vec3& position, const Vec3& look_at, double angle, int pixels_x, int pixels_y)
    : position_(position), look_at_(look_at), angle_(angle), pixels_x_(pixels_x), pixels_y_(pixels_y) {
    std::ostringstream problem;
    if (!is_finite(position) || !is_finite(look_at) || !std::isfinite(angle))
        problem << "position " << position << ", look_at " << look_at << " and angle " << angle
                << " must be finite numbers";
    else if (look_at == position)
        problem << "look_at " << look_at << " equals the position: the camera has no direction to look in";
    else if (!(angle > 0.0 && angle < pi))
        problem << "the angle (field of view) must lie strictly between 0 and pi, got " << angle;
    else if (pixels_x < 1 || pixels_y < 1)
        problem << "the resolution must be at least 1 x 1, got " << pixels_x << " x " << pixels_y;
    if (!problem.str().empty()) throw SceneError("Camera: " + problem.str());

    direction_ = normalize(look_at - position);
    if (!is_finite(direction_))
        throw SceneError("Camera: position and look_at are too close or too far apart to give a direction");
    width_ = image_right(direction_);
    height_ = cross(direction_, width_);
    pixelsize_ = 2.0 * std::tan(0.5 * angle) / pixels_x;
}

Camera Camera::with_resolution(int pixels_x, int pixels_y) const {
    return Camera(position_, look_at_, angle_, pixels_x, pixels_y);
}

}  // namespace rt
