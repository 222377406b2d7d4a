#pragma once
// The OpenGL lighting model (spec sections 2.14.1 to 2.14.6): parameters with the defaults of
// Table 2.10, their validation, a setup prepared once per state change, the scalar reference
// evaluation (RGBA and colour index), colour material and a batched SIMD evaluation.
// docs/lighting.md states the equation as implemented and the choices the spec leaves open.

#include "candela/color.hpp"
#include "candela/math.hpp"
#include "candela/palette.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace candela {

inline constexpr int kMaxLights = 8;

/// The spec's limit for shininess and spot exponent (Table 2.10).
inline constexpr float kSpecMaxExponent = 128;
/// The highest limit LightingParams::max_exponent may raise it to (as NV_light_max_exponent does).
inline constexpr float kMaxExponentCeiling = 1024;

struct Material { // spec Table 2.10 defaults
    Rgba ambient{0.2f, 0.2f, 0.2f, 1}, diffuse{0.8f, 0.8f, 0.8f, 1};
    Rgba specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
    float shininess = 0;
    float ambient_index = 0, diffuse_index = 1, specular_index = 1; // COLOR_INDEXES
    friend constexpr bool operator==(const Material&, const Material&) = default;
};

struct Light {
    bool enabled = false;
    Rgba ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1};
    Vec4 position{0, 0, 1, 0};     // EYE space (GL transforms at specification time)
    Vec3 spot_direction{0, 0, -1}; // EYE space
    float spot_exponent = 0, spot_cutoff = 180;
    float constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
    /// Table 2.10 defaults for light `index`: light 0 has diffuse and specular (1,1,1,1).
    static Light default_for(int index);
};

enum class ColorControl { SingleColor, SeparateSpecular };

struct LightModel {
    Rgba ambient{0.2f, 0.2f, 0.2f, 1};
    bool local_viewer = false, two_sided = false;
    ColorControl color_control = ColorControl::SingleColor;
};

enum class Face { Front, Back };
enum class FaceSet { Front, Back, FrontAndBack };
enum class ColorMaterialMode { Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse };

struct ColorMaterial {
    bool enabled = false;
    FaceSet faces = FaceSet::FrontAndBack;
    ColorMaterialMode mode = ColorMaterialMode::AmbientAndDiffuse;
};

/// Default lights: Light::default_for(i) for each i.
std::array<Light, kMaxLights> default_lights();

struct LightingParams {
    std::array<Light, kMaxLights> lights = default_lights();
    LightModel model;
    Material front, back;
    ColorMaterial color_material;
    float max_exponent = kSpecMaxExponent; // NV_light_max_exponent raises it (up to 1024)
};

/// An error message naming the field and its legal range, or nothing when every value is legal:
/// shininess and spot exponent in [0, max_exponent], spot cutoff in [0, 90] or exactly 180,
/// attenuation factors >= 0, max_exponent in [128, 1024]. NaN is out of every range.
std::optional<std::string> validate(const LightingParams&);

/// Whether colour material makes `face`'s property track the current colour.
struct TrackedProperties {
    bool emission = false, ambient = false, diffuse = false, specular = false;
    bool any() const { return emission || ambient || diffuse || specular; }
};
TrackedProperties tracked_properties(const ColorMaterial&, Face);

/// The material `m` with the properties `mode` names replaced by `color` (spec 2.14.3). The GL
/// layer uses it to make the replacement permanent; the evaluation applies it per vertex.
Material apply_color_material(Material m, ColorMaterialMode mode, Rgba color);

/// A light as the evaluation needs it: derived once per state change.
struct PreparedLight {
    int index = 0;           // GL light number
    bool positional = false; // position w != 0
    Vec4 position;           // as given (homogeneous, eye space)
    Vec3 point;              // position.xyz / position.w (positional lights only)
    Vec3 vp_infinite;        // normalize(position.xyz): VP of a directional light (V.w != 0)
    Vec3 half_infinite;      // normalize(vp_infinite + (0,0,1)): infinite light, infinite viewer
    bool spot = false;       // cutoff != 180
    Vec3 neg_spot_direction; // -normalize(spot_direction): cos(theta) = VP . this
    float cos_cutoff = -1, spot_exponent = 0;
    float k0 = 1, k1 = 0, k2 = 0;
    float directional_att_spot = 1;  // att * spot of a directional light (constant, V.w != 0)
    Rgba ambient, diffuse, specular; // light colours, for colour material
    float diffuse_weight = 0, specular_weight = 0; // dl_i and sl_i of colour-index lighting
};

/// One face's material with its light products, derived once per state change.
struct PreparedFace {
    Material material;
    TrackedProperties tracked; // colour material replaces these per vertex
    Rgb base;                  // e_cm + a_cm * a_cs (with the stored material)
    std::array<Rgb, kMaxLights> ambient_product{}, diffuse_product{}, specular_product{};
};

/// Built once per state change from valid params; throws std::invalid_argument with validate()'s
/// message otherwise.
class LightingSetup {
  public:
    explicit LightingSetup(const LightingParams&);

    /// Enabled lights only, in GL index order.
    const PreparedLight* lights() const { return lights_.data(); }
    int light_count() const { return light_count_; }
    /// The face a lit colour for `face` uses: Back only when two-sided (spec 2.14.1).
    const PreparedFace& face(Face f) const;
    bool uses_back_face(Face f) const { return f == Face::Back && params_.model.two_sided; }
    const LightingParams& params() const { return params_; }
    const LightModel& model() const { return params_.model; }

  private:
    LightingParams params_;
    std::array<PreparedLight, kMaxLights> lights_{};
    int light_count_ = 0;
    PreparedFace front_, back_;
};

struct LitColor { // UNCLAMPED; clamping is a later stage (clamp_lit_color)
    Rgba primary;
    Rgba secondary;
};

/// Scalar reference. eye_normal is used as given (the pipeline normalizes/rescales when GL asks).
/// Face::Back uses the back material and -normal when two-sided; when not two-sided it is the
/// front colour (spec: "both front and back colours = front material with n").
/// current_color feeds colour material when it is enabled, and is ignored otherwise.
LitColor light_vertex(const LightingSetup&, Face, Vec4 eye_position, Vec3 eye_normal,
                      Rgba current_color);

/// Colour-index lighting (2.14.5): the fractional lit index c' (before masking).
float light_vertex_index(const LightingSetup&, Face, Vec4 eye_position, Vec3 eye_normal);

/// Spec 2.14.6: every component of both colours clamped to [0,1] (NaN becomes 0).
inline LitColor clamp_lit_color(const LitColor& c) {
    return {clamp01(c.primary), clamp01(c.secondary)};
}

// Spec 2.14.6 for colour index: mask_color_index in candela/palette.hpp (one rule for the
// lighting stage, fog and the palette).

/// Batched structure-of-arrays evaluation (SIMD, runtime dispatch); same results as the scalar
/// reference within 1e-5 relative.
struct LightingBatchIn {
    std::size_t count;
    const float *px, *py, *pz, *pw; // eye positions
    const float *nx, *ny, *nz;      // eye normals
    const float *cr, *cg, *cb, *ca; // current colours (for color material; may be null when off)
};
struct LightingBatchOut {
    float *r, *g, *b, *a, *sr, *sg, *sb, *sa;
};
/// Throws std::invalid_argument when a needed pointer is null (colours are needed only when
/// colour material tracks a property of the face).
void light_batch(const LightingSetup&, Face, const LightingBatchIn&, const LightingBatchOut&);

} // namespace candela
