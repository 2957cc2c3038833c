#include "core/fast/accel.h"

#include <cmath>
#include <variant>

namespace rt {

namespace {

// The largest coordinate the scene uses: the yardstick for the margin below.
double scene_scale(const Scene& scene, const std::vector<Bounds>& boxes) {
    double scale = 0.0;
    auto extend = [&](const Vec3& p) {
        scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    };
    extend(scene.camera.position());
    for (const Vec3& light : scene.lights) extend(light);
    for (const Bounds& b : boxes) extend(b.lower), extend(b.upper);
    return scale;
}

// A hit point that an intersect() computes may lie a little outside the
// object: rounding in t, and in v + t*w. Each box is grown by a margin far
// above such rounding (1e-7 of the scene's size, where double rounding is
// about 1e-16) and far below anything an image can show, so the tree never
// drops a hit that the plain scan would find.
constexpr double relative_margin = 1e-7;

// Chooses between two objects hit at the same t: the one listed first.
bool before(const SceneObject* a, const SceneObject* b) { return a < b; }

}  // namespace

Accel::Accel(const Scene& scene) {
    std::vector<Bounds> boxes;  // of bounded_, in list order
    for (const SceneObject& object : scene.objects) {
        if (const auto* plane = std::get_if<Plane>(&object.shape())) {
            planes_.push_back(plane);
            plane_objects_.push_back(&object);
        } else if (const std::optional<Bounds> b = bounds_of(object)) {
            bounded_.push_back(&object);
            boxes.push_back(*b);
        }
    }
    const double scale = scene_scale(scene, boxes);
    for (Bounds& b : boxes) {
        const Vec3 s = b.size();
        b = padded(b, relative_margin * (scale + std::max({s.x, s.y, s.z})));
    }
    if (scene.objects.size() >= min_buffered_objects && bounded_.size() <= max_buffered_objects &&
        scene.lights.size() <= max_buffered_lights)
        make_buffers(scene, boxes);
    if (bounded_.size() >= min_tree_size) make_tree(boxes);
}

void Accel::make_buffers(const Scene& scene, const std::vector<Bounds>& boxes) {
    std::vector<Bounds> by_index(scene.objects.size());  // empty for planes
    for (std::size_t k = 0; k < bounded_.size(); ++k) by_index[std::size_t(bounded_[k] - scene.objects.data())] = boxes[k];
    const std::size_t longest = bounded_.size() >= min_tree_size ? longest_buffer_list : scene.objects.size();
    buffers_.reserve(1 + scene.lights.size());
    buffers_.emplace_back(scene.camera.position(), scene, by_index, longest);
    for (const Vec3& light : scene.lights)
        if (buffer_at(light) == nullptr) buffers_.emplace_back(light, scene, by_index, longest);
}

void Accel::make_tree(const std::vector<Bounds>& boxes) {
    tree_ = Bvh(boxes);
    // Copies of the objects in leaf order: the objects a ray asks one after
    // the other then lie side by side in memory (a large scene's list is
    // far bigger than the processor's caches). A copy answers intersect()
    // exactly as the original; the original's address is the answer.
    leaf_objects_.reserve(bounded_.size());
    std::vector<const SceneObject*> originals(bounded_.size());
    for (std::size_t k = 0; k < bounded_.size(); ++k) {
        originals[k] = bounded_[tree_.items()[k]];
        leaf_objects_.push_back(*originals[k]);
    }
    bounded_.swap(originals);
}

Obstacle Accel::nearest(const Vec3& v, const Vec3& w) const {
    Obstacle best;
    auto consider = [&best](const SceneObject* object, double t) {
        if (t < best.t || (t == best.t && best.object != nullptr && before(object, best.object)))
            best.t = t, best.object = object;
    };
    if (const DirectionBuffer* buffer = buffer_at(v)) {
        const DirectionBuffer::Candidates c = buffer->candidates(w);
        if (c.known) {
            for (auto k = c.begin; k != c.end; ++k) consider(*k, (*k)->intersect(v, w));
            return best;
        }
    }
    for (std::size_t k = 0; k < planes_.size(); ++k) consider(plane_objects_[k], planes_[k]->intersect(v, w));
    if (tree_.empty()) {
        for (const SceneObject* object : bounded_) consider(object, object->intersect(v, w));
        return best;
    }
    tree_.traverse(BoxRay(v, w), best.t, [&](std::uint32_t first, std::uint32_t count) {
        for (std::uint32_t k = first; k < first + count; ++k) {
            const double t = leaf_objects_[k].intersect(v, w);
            if (t <= best.t) consider(bounded_[k], t);
        }
        return false;  // look on: a nearer object may follow
    });
    return best;
}

bool Accel::is_nearest(const Vec3& v, const Vec3& w, const SceneObject& self, double t_self) const {
    if (!(t_self < inf)) return false;  // also NaN: the plain scan never picks it
    auto in_front = [&](const SceneObject* object, double t) {
        return object != &self && (t < t_self || (t == t_self && before(object, &self)));
    };
    if (const DirectionBuffer* buffer = buffer_at(v)) {
        const DirectionBuffer::Candidates c = buffer->candidates(w);
        if (c.known) {
            for (auto k = c.begin; k != c.end; ++k)
                if (*k != &self && in_front(*k, (*k)->intersect(v, w))) return false;
            return true;
        }
    }
    for (std::size_t k = 0; k < planes_.size(); ++k)
        if (in_front(plane_objects_[k], planes_[k]->intersect(v, w))) return false;
    if (tree_.empty()) {
        for (const SceneObject* object : bounded_)
            if (object != &self && in_front(object, object->intersect(v, w))) return false;
        return true;
    }
    const bool blocked = tree_.traverse(BoxRay(v, w), t_self, [&](std::uint32_t first, std::uint32_t count) {
        for (std::uint32_t k = first; k < first + count; ++k)
            if (bounded_[k] != &self && in_front(bounded_[k], leaf_objects_[k].intersect(v, w))) return true;
        return false;
    });
    return !blocked;
}

namespace {
thread_local const Scene* active_scene = nullptr;
thread_local const Accel* active_accel = nullptr;
}  // namespace

UseAccel::UseAccel(const Scene& scene, const Accel* accel)
    : previous_scene_(active_scene), previous_accel_(active_accel) {
    active_scene = &scene;
    active_accel = accel;
}

UseAccel::~UseAccel() {
    active_scene = previous_scene_;
    active_accel = previous_accel_;
}

const Accel* accel_for(const Scene& scene) { return active_scene == &scene ? active_accel : nullptr; }

}  // namespace rt
