// The given SceneObject::shader of reference/shading.cpp, for the test
// fixtures that replace shading.cpp (each fixture changes only one of the
// exercise functions; this part is not an exercise).
Vec3 SceneObject::shader(const Vec3& p, const Vec3& c_in, const Scene& scene, int depth) const {
    const Object& look = this->look();
    const Vec3 c = normalize(c_in);
    const Vec3 n = get_normal(p);
    if (look.transparency > 0.0 && dot(n, c) < 0.0) {
        if (depth <= 0) return {0.0, 0.0, 0.0};
        return look.transparency * refraction_shader(c, n, p, *this, scene, depth - 1) * look.color;
    }
    Vec3 color = look.ambient * look.color;
    if (look.diffuse > 0.0) {
        for (const Vec3& light : scene.lights) {
            if (!light_reaches(scene, light, p, *this)) continue;
            const Vec3 l = -normalize(p - light);
            color += look.diffuse * diffuse_shader(l, n) * look.color;
        }
    }
    if (look.reflection > 0.0 && depth > 0)
        color += look.reflection * reflection_shader(c, n, p, scene, depth - 1) * look.color;
    if (look.transparency > 0.0 && depth > 0)
        color += look.transparency * refraction_shader(c, n, p, *this, scene, depth - 1) * look.color;
    return color;
}
