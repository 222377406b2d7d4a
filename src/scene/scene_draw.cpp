#include "candela/scene_draw.hpp"

#include "candela/transforms.hpp"

#include <stdexcept>

namespace candela {

Mat4 transform_matrix(const std::vector<TransformOp>& ops) {
    Mat4 m;
    for (const TransformOp& op : ops) {
        switch (op.kind) {
        case TransformOp::Kind::Translate:
            m = m * translation(op.vector.x, op.vector.y, op.vector.z);
            break;
        case TransformOp::Kind::Rotate:
            m = m * rotation(op.angle, op.vector.x, op.vector.y, op.vector.z);
            break;
        case TransformOp::Kind::Scale:
            m = m * scaling(op.vector.x, op.vector.y, op.vector.z);
            break;
        case TransformOp::Kind::Matrix:
            m = m * op.matrix;
            break;
        }
    }
    return m;
}

std::string_view shape_name(const ShapeDesc& shape) {
    constexpr std::string_view names[] = {"sphere", "cube",  "torus",  "cylinder", "cone",
                                          "disk",   "plane", "teapot", "obj"};
    return names[shape.index()];
}

Mat4 view_matrix(const CameraDesc& c) {
    return look_at(c.position, c.target, c.up);
}

Mat4 projection_matrix(const CameraDesc& c, double aspect) {
    const auto& b = c.bounds;
    switch (c.projection) {
    case Projection::Perspective:
        return perspective(c.fov, aspect, c.z_near, c.z_far);
    case Projection::Frustum:
        return frustum(b[0], b[1], b[2], b[3], c.z_near, c.z_far);
    case Projection::Ortho:
        return ortho(b[0], b[1], b[2], b[3], c.z_near, c.z_far);
    }
    return {};
}

std::array<Light, kMaxLights> eye_space_lights(const SceneDescription& scene, const Mat4& view) {
    std::array<Light, kMaxLights> out = default_lights();
    for (std::size_t i = 0; i < scene.lights.size() && i < out.size(); ++i) {
        Light l = scene.lights[i];
        l.position = view * l.position;
        l.spot_direction = transform_direction(view, l.spot_direction);
        out[i] = l;
    }
    return out;
}

Mesh build_shape_mesh(const ShapeDesc& shape) {
    struct Build {
        Mesh operator()(const SphereParams& p) const { return make_sphere(p); }
        Mesh operator()(const CubeParams& p) const { return make_cube(p); }
        Mesh operator()(const TorusParams& p) const { return make_torus(p); }
        Mesh operator()(const CylinderParams& p) const { return make_cylinder(p); }
        Mesh operator()(const ConeParams& p) const { return make_cone(p); }
        Mesh operator()(const DiskParams& p) const { return make_disk(p); }
        Mesh operator()(const PlaneParams& p) const { return make_plane(p); }
        Mesh operator()(const TeapotParams& p) const { return make_teapot(p); }
        Mesh operator()(const ObjShape&) const {
            throw std::invalid_argument("an OBJ shape has no built-in mesh");
        }
    };
    return std::visit(Build{}, shape);
}

std::vector<DrawItem> object_draw_items(const ObjectDesc& o) {
    const auto materials = [&o](const std::optional<Material>& part) {
        DrawItem d;
        const Material front = o.material ? *o.material : (part ? *part : Material{});
        d.front = front;
        d.back = o.back_material ? *o.back_material : front;
        return d;
    };
    std::vector<DrawItem> items;
    if (const auto* obj = std::get_if<ObjShape>(&o.shape)) {
        if (!obj->model)
            throw std::invalid_argument("OBJ " + obj->path.string() +
                                        " was not loaded (scene read without files)");
        for (const ObjPart& part : obj->model->parts) {
            DrawItem d = materials(obj->mtl_materials ? part.material : std::nullopt);
            d.mesh = part.mesh;
            items.push_back(std::move(d));
        }
        return items;
    }
    DrawItem d = materials(std::nullopt);
    d.mesh = build_shape_mesh(o.shape);
    items.push_back(std::move(d));
    return items;
}

SceneShadeModel shade_model_of(const SceneDescription& scene, const ObjectDesc& object) {
    return object.shade_model.value_or(scene.shade_model);
}

const BlendState& blend_of(const SceneDescription& scene, const ObjectDesc& object) {
    return object.blend ? *object.blend : scene.blend;
}

Palette make_palette(const SceneDescription& scene) {
    const int bits = scene.output.format.index_bits > 0 ? scene.output.format.index_bits : 8;
    if (!scene.color_index) return Palette::grayscale(bits);
    Palette p(bits);
    const ColorIndexDesc& d = *scene.color_index;
    for (std::size_t i = 0; i < d.entries.size() && i < p.size(); ++i)
        p.set(static_cast<std::uint32_t>(i), d.entries[i]);
    for (const PaletteRamp& r : d.ramps)
        for (int k = 0; k < r.count; ++k) {
            const float t = r.count > 1 ? float(k) / float(r.count - 1) : 0.0f;
            const auto mix = [t](float a, float b) { return a + (b - a) * t; };
            const auto entry = static_cast<std::uint32_t>(r.first + k);
            if (entry < p.size())
                p.set(entry, {mix(r.from.r, r.to.r), mix(r.from.g, r.to.g), mix(r.from.b, r.to.b),
                              mix(r.from.a, r.to.a)});
        }
    return p;
}

LightingParams lighting_params(const SceneDescription& scene,
                               const std::array<Light, kMaxLights>& eye_lights,
                               const ObjectDesc& object, const DrawItem& item) {
    LightingParams p;
    p.lights = eye_lights;
    p.model = scene.light_model;
    p.front = item.front;
    p.back = item.back;
    p.color_material = object.color_material;
    return p;
}

} // namespace candela
