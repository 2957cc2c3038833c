// A right answer to exercise 24, for the fixtures of glass.cpp.
Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    Vec3 normal = n;
    double eta = 1.0 / object.look().refractive_index;
    if (dot(n, c) < 0.0) {  // from inside
        normal = -n;
        eta = object.look().refractive_index;
    }
    const double R = reflectance(dot(normal, c), eta);
    Vec3 color = R * trace_from(object, p, reflected_direction(c, normal), scene, depth);
    if (R < 1.0) color += (1.0 - R) * trace_from(object, p, refracted_direction(c, normal, eta), scene, depth);
    return color;
}
