#pragma once
// From a SceneDescription to what a renderer draws: the camera's matrices, the lights in eye
// space, each object's model matrix, meshes and materials, the colour-index palette. Nothing here
// knows the renderer; `candela render` calls these and hands the results to it.

#include "candela/palette.hpp"
#include "candela/scene.hpp"

#include <vector>

namespace candela {

/// gluLookAt(position, target, up).
Mat4 view_matrix(const CameraDesc& camera);
/// gluPerspective(fov, aspect, near, far), or glFrustum / glOrtho with the bounds (aspect unused).
Mat4 projection_matrix(const CameraDesc& camera, double aspect);

/// The scene's lights as GL holds them after the program specified them with `view` on the
/// modelview stack: positions multiplied by view, spot directions by its upper 3x3 (spec 2.14.2).
/// Lights not listed are Light::default_for(i), disabled.
std::array<Light, kMaxLights> eye_space_lights(const SceneDescription& scene, const Mat4& view);

/// What one glBegin/glEnd's worth of an object needs beyond the mesh.
struct DrawItem {
    Mesh mesh; ///< in object space
    Material front, back;
};

/// The object's meshes: one for a built-in shape, one per material for an OBJ. The materials are
/// the object's (material / back_material, back defaulting to the front), else the OBJ part's
/// MTL material (when mtl_materials), else GL's default material. Throws std::invalid_argument
/// when the object's OBJ model was not loaded (a scene parsed without files).
std::vector<DrawItem> object_draw_items(const ObjectDesc& object);

/// The mesh of a built-in shape (std::invalid_argument for ObjShape).
Mesh build_shape_mesh(const ShapeDesc& shape);

/// The object's model matrix: transform_matrix(object.transform).
inline Mat4 model_matrix(const ObjectDesc& object) {
    return transform_matrix(object.transform);
}

/// The object's effective shade model and blend state (its own, else the scene's).
SceneShadeModel shade_model_of(const SceneDescription& scene, const ObjectDesc& object);
const BlendState& blend_of(const SceneDescription& scene, const ObjectDesc& object);

/// The palette of a colour-index scene: 2^index_bits entries, `entries` then `ramps` written
/// over black; without a color_index section, a grey ramp (Palette::grayscale).
Palette make_palette(const SceneDescription& scene);

/// The LightingParams of one draw item under eye_space_lights (two-sided etc. from the scene).
LightingParams lighting_params(const SceneDescription& scene,
                               const std::array<Light, kMaxLights>& eye_lights,
                               const ObjectDesc& object, const DrawItem& item);

} // namespace candela
