/* gl_state_queries: sets fixed-function state and prints what glGet* and glGetError report, one
 * "name: values" line each, to stdout, so two GL implementations can be compared as text. Covers
 * initial values, light positions and spot directions transformed at specification time, matrices,
 * colour-material tracking, conversions of queried values, and the error codes of invalid calls.
 * Only implementation-independent values are printed (no strings, no limits beyond GL_MAX_LIGHTS,
 * no depth or stencil sizes). Also writes a PNG of one trivial draw. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 64, HEIGHT = 64 };

static const char* error_name(GLenum e) {
    switch (e) {
    case GL_NO_ERROR:
        return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW:
        return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
        return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    default:
        return "not an error code";
    }
}

/* Names of the state values printed below (0 is GL_ZERO here, never GL_NO_ERROR); anything else
 * prints in hex into the caller's buffer. */
static const char* enum_name(GLenum e, char hex[16]) {
    static const struct {
        GLenum value;
        const char* name;
    } kNames[] = {
        {GL_MODELVIEW, "GL_MODELVIEW"},
        {GL_PROJECTION, "GL_PROJECTION"},
        {GL_SMOOTH, "GL_SMOOTH"},
        {GL_FLAT, "GL_FLAT"},
        {GL_CCW, "GL_CCW"},
        {GL_CW, "GL_CW"},
        {GL_EXP, "GL_EXP"},
        {GL_EXP2, "GL_EXP2"},
        {GL_LINEAR, "GL_LINEAR"},
        {GL_FRONT, "GL_FRONT"},
        {GL_BACK, "GL_BACK"},
        {GL_FRONT_AND_BACK, "GL_FRONT_AND_BACK"},
        {GL_AMBIENT_AND_DIFFUSE, "GL_AMBIENT_AND_DIFFUSE"},
        {GL_DIFFUSE, "GL_DIFFUSE"},
        {GL_SINGLE_COLOR, "GL_SINGLE_COLOR"},
        {GL_SEPARATE_SPECULAR_COLOR, "GL_SEPARATE_SPECULAR_COLOR"},
        {GL_LESS, "GL_LESS"},
        {GL_ALWAYS, "GL_ALWAYS"},
        {GL_ZERO, "GL_ZERO"},
        {GL_ONE, "GL_ONE"},
        {GL_MODULATE, "GL_MODULATE"},
    };
    for (size_t i = 0; i < sizeof kNames / sizeof kNames[0]; ++i)
        if (kNames[i].value == e) return kNames[i].name;
    snprintf(hex, 16, "0x%04X", (unsigned)e);
    return hex;
}

/* Five decimals; tiny values print as 0 so that -4e-8 from cos(90 degrees) and an exact 0 agree. */
static void print_floats(const char* name, const float* v, int count) {
    printf("%s:", name);
    for (int i = 0; i < count; ++i) printf(" %.5f", fabsf(v[i]) < 5e-6f ? 0.0f : v[i]);
    printf("\n");
}

static void print_get_float(const char* name, GLenum pname, int count) {
    float v[16] = {0};
    glGetFloatv(pname, v);
    print_floats(name, v, count);
}

static void print_enum(const char* name, GLint value) {
    char hex[16];
    printf("%s: %s\n", name, enum_name((GLenum)value, hex));
}

static void print_get_enum(const char* name, GLenum pname) {
    GLint v = 0;
    glGetIntegerv(pname, &v);
    print_enum(name, v);
}

static void print_get_int(const char* name, GLenum pname) {
    GLint v = 0;
    glGetIntegerv(pname, &v);
    printf("%s: %d\n", name, (int)v);
}

static void print_enabled(const char* name, GLenum cap) {
    printf("glIsEnabled(%s): %d\n", name, (int)glIsEnabled(cap));
}

static void print_light(const char* name, GLenum light, GLenum pname, int count) {
    float v[4] = {0};
    glGetLightfv(light, pname, v);
    print_floats(name, v, count);
}

static void print_material(const char* name, GLenum face, GLenum pname, int count) {
    float v[4] = {0};
    glGetMaterialfv(face, pname, v);
    print_floats(name, v, count);
}

/* Prints the error the preceding call raised, then checks that reading it cleared it. */
static void print_error(const char* call) {
    const GLenum first = glGetError();
    const GLenum second = glGetError();
    printf("error after %s: %s", call, error_name(first));
    if (second != GL_NO_ERROR) printf(" (then %s: not cleared)", error_name(second));
    printf("\n");
}

static void initial_state(void) {
    print_get_enum("GL_MATRIX_MODE", GL_MATRIX_MODE);
    print_get_enum("GL_SHADE_MODEL", GL_SHADE_MODEL);
    print_get_enum("GL_FRONT_FACE", GL_FRONT_FACE);
    print_get_int("GL_MAX_LIGHTS", GL_MAX_LIGHTS);
    print_get_int("GL_RED_BITS", GL_RED_BITS);
    print_get_int("GL_ALPHA_BITS", GL_ALPHA_BITS);
    print_get_int("GL_RGBA_MODE", GL_RGBA_MODE);
    print_get_float("GL_CURRENT_COLOR", GL_CURRENT_COLOR, 4);
    print_get_float("GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
    print_get_float("GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
    print_get_int("GL_LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER);
    print_get_int("GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE);
    print_get_enum("GL_LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL);
    print_light("GL_LIGHT0 GL_AMBIENT", GL_LIGHT0, GL_AMBIENT, 4);
    print_light("GL_LIGHT0 GL_DIFFUSE", GL_LIGHT0, GL_DIFFUSE, 4);
    print_light("GL_LIGHT0 GL_SPECULAR", GL_LIGHT0, GL_SPECULAR, 4);
    print_light("GL_LIGHT1 GL_DIFFUSE", GL_LIGHT1, GL_DIFFUSE, 4);
    print_light("GL_LIGHT1 GL_SPECULAR", GL_LIGHT1, GL_SPECULAR, 4);
    print_light("GL_LIGHT0 GL_POSITION", GL_LIGHT0, GL_POSITION, 4);
    print_light("GL_LIGHT0 GL_SPOT_DIRECTION", GL_LIGHT0, GL_SPOT_DIRECTION, 3);
    print_light("GL_LIGHT0 GL_SPOT_EXPONENT", GL_LIGHT0, GL_SPOT_EXPONENT, 1);
    print_light("GL_LIGHT0 GL_SPOT_CUTOFF", GL_LIGHT0, GL_SPOT_CUTOFF, 1);
    print_light("GL_LIGHT0 GL_CONSTANT_ATTENUATION", GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    print_light("GL_LIGHT0 GL_LINEAR_ATTENUATION", GL_LIGHT0, GL_LINEAR_ATTENUATION, 1);
    print_light("GL_LIGHT0 GL_QUADRATIC_ATTENUATION", GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1);
    print_material("GL_FRONT GL_AMBIENT", GL_FRONT, GL_AMBIENT, 4);
    print_material("GL_FRONT GL_DIFFUSE", GL_FRONT, GL_DIFFUSE, 4);
    print_material("GL_FRONT GL_SPECULAR", GL_FRONT, GL_SPECULAR, 4);
    print_material("GL_FRONT GL_EMISSION", GL_FRONT, GL_EMISSION, 4);
    print_material("GL_FRONT GL_SHININESS", GL_FRONT, GL_SHININESS, 1);
    print_get_enum("GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE);
    print_get_enum("GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER);
    print_get_enum("GL_FOG_MODE", GL_FOG_MODE);
    print_get_float("GL_FOG_DENSITY", GL_FOG_DENSITY, 1);
    print_get_float("GL_FOG_START", GL_FOG_START, 1);
    print_get_float("GL_FOG_END", GL_FOG_END, 1);
    print_get_float("GL_FOG_COLOR", GL_FOG_COLOR, 4);
    print_get_enum("GL_DEPTH_FUNC", GL_DEPTH_FUNC);
    print_get_enum("GL_BLEND_SRC", GL_BLEND_SRC);
    print_get_enum("GL_BLEND_DST", GL_BLEND_DST);
    print_get_enum("GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
    GLint env_mode = 0;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &env_mode);
    print_enum("GL_TEXTURE_ENV_MODE", env_mode);
    print_error("the initial-state queries");
    print_enabled("GL_LIGHTING", GL_LIGHTING);
    print_enabled("GL_LIGHT0", GL_LIGHT0);
    print_enabled("GL_COLOR_MATERIAL", GL_COLOR_MATERIAL);
    print_enabled("GL_NORMALIZE", GL_NORMALIZE);
    print_enabled("GL_FOG", GL_FOG);
    print_enabled("GL_DEPTH_TEST", GL_DEPTH_TEST);
    print_enabled("GL_BLEND", GL_BLEND);
    print_enabled("GL_DITHER", GL_DITHER);
    print_get_int("GL_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH);
}

/* A non-uniform scale makes "transformed by the modelview's upper 3x3" (the spot direction) and
 * "by its inverse transpose" (normals) give different answers. */
static void transformed_at_specification(void) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glScalef(2.0f, 3.0f, 0.5f);
    print_get_float("GL_MODELVIEW_MATRIX T(1,2,3) R(90,z) S(2,3,0.5)", GL_MODELVIEW_MATRIX, 16);

    const float point[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float direction[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    const float spot[3] = {1.0f, 1.0f, 1.0f};
    const float homogeneous[4] = {1.0f, 1.0f, 1.0f, 2.0f};
    glLightfv(GL_LIGHT1, GL_POSITION, point);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot);
    glLightfv(GL_LIGHT2, GL_POSITION, direction);
    glLightfv(GL_LIGHT3, GL_POSITION, homogeneous);
    glLoadIdentity(); /* the stored values must not follow later modelview changes */
    print_light("GL_LIGHT1 GL_POSITION of (1,1,1,1)", GL_LIGHT1, GL_POSITION, 4);
    print_light("GL_LIGHT1 GL_SPOT_DIRECTION of (1,1,1)", GL_LIGHT1, GL_SPOT_DIRECTION, 3);
    print_light("GL_LIGHT2 GL_POSITION of (1,0,0,0)", GL_LIGHT2, GL_POSITION, 4);
    print_light("GL_LIGHT3 GL_POSITION of (1,1,1,2)", GL_LIGHT3, GL_POSITION, 4);

    /* Colours are stored as given: negative and greater-than-one light colours are legal. */
    const float odd_color[4] = {2.0f, -1.0f, 0.5f, 0.75f};
    glLightfv(GL_LIGHT1, GL_DIFFUSE, odd_color);
    print_light("GL_LIGHT1 GL_DIFFUSE of (2,-1,0.5,0.75)", GL_LIGHT1, GL_DIFFUSE, 4);
    print_error("glLightfv(GL_DIFFUSE, (2,-1,0.5,0.75))");

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 3.0, -2.0, 1.0, 1.5, 20.0);
    print_get_float("GL_PROJECTION_MATRIX glFrustum(-1,3,-2,1,1.5,20)", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glOrtho(-2.0, 6.0, -1.0, 3.0, -4.0, 12.0);
    print_get_float("GL_PROJECTION_MATRIX glOrtho(-2,6,-1,3,-4,12)", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glPushMatrix();
    print_get_int("GL_MODELVIEW_STACK_DEPTH after two pushes", GL_MODELVIEW_STACK_DEPTH);
    glPopMatrix();
    glPopMatrix();
}

static void color_and_conversions(void) {
    glColor4ub(255, 128, 0, 64);
    print_get_float("GL_CURRENT_COLOR after glColor4ub(255,128,0,64)", GL_CURRENT_COLOR, 4);
    glColor3s(16384, -16384, 32767);
    print_get_float("GL_CURRENT_COLOR after glColor3s(16384,-16384,32767)", GL_CURRENT_COLOR, 4);
    glNormal3b(127, -128, 64);
    print_get_float("GL_CURRENT_NORMAL after glNormal3b(127,-128,64)", GL_CURRENT_NORMAL, 3);

    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.25f, 0.5f, 0.75f, 0.625f);
    print_material("GL_FRONT GL_DIFFUSE tracking glColor4f(0.25,0.5,0.75,0.625)", GL_FRONT,
                   GL_DIFFUSE, 4);
    print_material("GL_BACK GL_DIFFUSE (not tracked)", GL_BACK, GL_DIFFUSE, 4);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(0.9f, 0.9f, 0.9f, 1.0f);
    print_material("GL_FRONT GL_DIFFUSE after tracking stopped", GL_FRONT, GL_DIFFUSE, 4);
    print_get_enum("GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE);
    print_get_enum("GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);

    /* Float state read as integers rounds to the nearest integer. */
    glFogf(GL_FOG_START, 4.4f);
    glFogf(GL_FOG_END, 22.6f);
    print_get_int("GL_FOG_START 4.4 as integer", GL_FOG_START);
    print_get_int("GL_FOG_END 22.6 as integer", GL_FOG_END);
    glFogi(GL_FOG_MODE, GL_EXP2);
    print_get_enum("GL_FOG_MODE", GL_FOG_MODE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    print_get_enum("GL_LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

static void errors(void) {
    print_error("no call");
    glMaterialf(GL_FRONT, GL_SHININESS, 129.0f);
    print_error("glMaterialf(GL_SHININESS, 129)");
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    print_error("glMaterialf(GL_SHININESS, 128)");
    print_material("GL_FRONT GL_SHININESS", GL_FRONT, GL_SHININESS, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, -0.5f);
    print_error("glMaterialf(GL_SHININESS, -0.5)");
    print_material("GL_FRONT GL_SHININESS unchanged", GL_FRONT, GL_SHININESS, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0f);
    print_error("glLightf(GL_SPOT_CUTOFF, 95)");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    print_error("glLightf(GL_SPOT_CUTOFF, 90)");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    print_error("glLightf(GL_SPOT_CUTOFF, 180)");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f);
    print_error("glLightf(GL_SPOT_EXPONENT, 128.5)");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0f);
    print_error("glLightf(GL_SPOT_EXPONENT, -1)");
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.5f);
    print_error("glLightf(GL_CONSTANT_ATTENUATION, -0.5)");
    GLint max_lights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glLightfv((GLenum)(GL_LIGHT0 + max_lights), GL_DIFFUSE, one);
    print_error("glLightfv(GL_LIGHT0 + GL_MAX_LIGHTS, GL_DIFFUSE)");
    glMaterialfv(GL_FRONT, GL_POSITION, one);
    print_error("glMaterialfv(GL_FRONT, GL_POSITION)");
    glColorMaterial(GL_FRONT, GL_SHININESS);
    print_error("glColorMaterial(GL_FRONT, GL_SHININESS)");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_LINE);
    print_error("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_LINE)");
    glShadeModel(GL_LINE);
    print_error("glShadeModel(GL_LINE)");
    glFogf(GL_FOG_DENSITY, -1.0f);
    print_error("glFogf(GL_FOG_DENSITY, -1)");
    print_get_float("GL_FOG_DENSITY unchanged", GL_FOG_DENSITY, 1);
    glFogi(GL_FOG_MODE, GL_LINE);
    print_error("glFogi(GL_FOG_MODE, GL_LINE)");
    glDepthFunc(GL_ONE);
    print_error("glDepthFunc(GL_ONE)");
    glEnable(0x1234);
    print_error("glEnable(0x1234)");
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    print_error("glPopMatrix() at depth 1");
    glMatrixMode(GL_TEXTURE_ENV);
    print_error("glMatrixMode(GL_TEXTURE_ENV)");

    glBegin(GL_TRIANGLES);
    glShadeModel(GL_FLAT);
    glEnd();
    print_error("glShadeModel inside glBegin/glEnd");
    print_get_enum("GL_SHADE_MODEL unchanged", GL_SHADE_MODEL);
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    glEnd();
    print_error("glBegin inside glBegin/glEnd");
    glEnd();
    print_error("glEnd without glBegin");
}

/* glGetTexImage: texels back with pack modes, a luminance texture through Table 6.1, a cube face
   and the errors (the text is compared with Mesa line by line). */
static void print_bytes(const char* name, const unsigned char* v, int count) {
    printf("%s:", name);
    for (int i = 0; i < count; ++i) printf(" %d", v[i]);
    printf("\n");
}

static void texture_readback(void) {
    GLuint tex[3];
    glGenTextures(3, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const unsigned char rgb[3 * 2 * 3] = {1,  2,  3,  11, 12, 13, 21, 22, 23,
                                          31, 32, 33, 41, 42, 43, 51, 52, 53};
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    unsigned char out[64];
    memset(out, 0xEE, sizeof out);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_BYTE, out);
    print_bytes("glGetTexImage RGB8 as BGRA, row length 5, alignment 8, skip 1", out, 64);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);

    const unsigned char lum[2] = {51, 153};
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, 2, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    memset(out, 0xEE, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    print_bytes("glGetTexImage LUMINANCE8 as RGBA", out, 8);
    memset(out, 0xEE, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, out);
    print_bytes("glGetTexImage LUMINANCE8 as LUMINANCE_ALPHA", out, 4);

    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
    for (int f = 0; f < 6; ++f) {
        const unsigned char texel[4] = {(unsigned char)(10 + f), 200, 3, (unsigned char)(250 - f)};
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, 1, 1, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, texel);
    }
    memset(out, 0xEE, sizeof out);
    glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    print_bytes("glGetTexImage cube NEGATIVE_Y", out, 4);
    glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    print_error("glGetTexImage(GL_TEXTURE_CUBE_MAP)");
    glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    print_error("glGetTexImage(level -1)");

    glBindTexture(GL_TEXTURE_2D, 0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    glDeleteTextures(3, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void trivial_draw(void) {
    /* Clear values that are exact in 8 bits (51/255, 102/255, 204/255). */
    glClearColor(0.2f, 0.4f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, WIDTH, HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f), glVertex2f(-0.8f, -0.7f);
    glColor3f(0.0f, 1.0f, 0.0f), glVertex2f(0.9f, -0.5f);
    glColor3f(0.0f, 0.0f, 1.0f), glVertex2f(-0.2f, 0.85f);
    glEnd();
    glFinish();
    unsigned char pixel[4] = {0};
    glReadPixels(2, HEIGHT - 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    printf("glReadPixels of the cleared corner: %d %d %d %d\n", pixel[0], pixel[1], pixel[2],
           pixel[3]);
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "gl_state_queries.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "gl_state_queries: could not create an RGBA OSMesa context\n");
        return 1;
    }

    initial_state();
    transformed_at_specification();
    color_and_conversions();
    errors();
    texture_readback();
    trivial_draw();

    const int pending = gl_check_errors("gl_state_queries");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return pending == 0 && written ? 0 : 1;
}
