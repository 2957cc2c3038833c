// The pinhole camera: where it stands, where it looks, how wide it sees.
//
// For every pixel it produces a ray v + t*w: v is the camera position, w
// points from the camera through the pixel's centre on the image plane,
// which lies at distance 1 in front of the camera.
#pragma once

#include "core/vec3.h"

namespace rt {

struct Ray {
    Vec3 v;  // origin
    Vec3 w;  // direction (not of length 1)
};

class Camera {
public:
    // angle: the horizontal field of view in radians (the course uses 0.25*pi).
    // Throws SceneError if look_at == position, angle is not in (0, pi), the
    // resolution is not positive, or any number is not finite.
    Camera(const Vec3& position, const Vec3& look_at, double angle, int pixels_x = 640, int pixels_y = 480);

    // The same camera with another resolution. The horizontal field of view
    // stays the same; the pixels stay square.
    Camera with_resolution(int pixels_x, int pixels_y) const;

    // The ray through the centre of the pixel in row i (0 = top) and column j
    // (0 = left).
    Ray ray(int i, int j) const {
        const Vec3 dy = ((i - 0.5 * (pixels_y_ - 1)) * pixelsize_) * height_;
        const Vec3 dx = ((j - 0.5 * (pixels_x_ - 1)) * pixelsize_) * width_;
        return {position_, direction_ + dx + dy};
    }

    const Vec3& position() const { return position_; }
    const Vec3& look_at() const { return look_at_; }
    double angle() const { return angle_; }
    int pixels_x() const { return pixels_x_; }
    int pixels_y() const { return pixels_y_; }

    // The camera's frame: direction (unit, towards look_at), width (unit,
    // to the right in the image) and height (unit, downwards in the image).
    const Vec3& direction() const { return direction_; }
    const Vec3& width() const { return width_; }
    const Vec3& height() const { return height_; }
    double pixelsize() const { return pixelsize_; }

private:
    Vec3 position_, look_at_;
    double angle_;
    int pixels_x_, pixels_y_;
    Vec3 direction_, width_, height_;
    double pixelsize_;
};

}  // namespace rt
