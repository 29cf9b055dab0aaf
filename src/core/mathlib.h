/* mathlib.h — the small linear algebra the renderer needs.
 *
 * Vectors are plain structs passed by value; matrices are column-major
 * float[16] as OpenGL expects them. Everything is static inline so only what
 * is used reaches the release binary.
 */
#ifndef MM_CORE_MATHLIB_H
#define MM_CORE_MATHLIB_H

#include <math.h>

#define MM_PI 3.14159265358979f

typedef struct vec3 {
    float x, y, z;
} vec3;

typedef struct mat4 {
    float m[16];
} mat4;

static inline vec3 vec3_make(float x, float y, float z) { return (vec3){x, y, z}; }
static inline vec3 vec3_add(vec3 a, vec3 b) { return (vec3){a.x + b.x, a.y + b.y, a.z + b.z}; }
static inline vec3 vec3_sub(vec3 a, vec3 b) { return (vec3){a.x - b.x, a.y - b.y, a.z - b.z}; }
static inline vec3 vec3_scale(vec3 a, float s) { return (vec3){a.x * s, a.y * s, a.z * s}; }
static inline float vec3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 vec3_cross(vec3 a, vec3 b)
{
    return (vec3){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static inline float vec3_length(vec3 a) { return sqrtf(vec3_dot(a, a)); }
static inline vec3 vec3_normalize(vec3 a)
{
    float length = vec3_length(a);
    return length > 0 ? vec3_scale(a, 1.0f / length) : a;
}
static inline vec3 vec3_lerp(vec3 a, vec3 b, float t) { return vec3_add(a, vec3_scale(vec3_sub(b, a), t)); }

static inline mat4 mat4_identity(void)
{
    return (mat4){{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
}

static inline mat4 mat4_mul(mat4 a, mat4 b)
{
    mat4 r;
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++) {
            float sum = 0;
            for (int k = 0; k < 4; k++)
                sum += a.m[k * 4 + row] * b.m[col * 4 + k];
            r.m[col * 4 + row] = sum;
        }
    return r;
}

static inline mat4 mat4_perspective(float fov_y_radians, float aspect, float near_plane, float far_plane)
{
    float f = 1.0f / tanf(fov_y_radians * 0.5f);
    mat4 r = {{0}};
    r.m[0] = f / aspect;
    r.m[5] = f;
    r.m[10] = (far_plane + near_plane) / (near_plane - far_plane);
    r.m[11] = -1;
    r.m[14] = 2 * far_plane * near_plane / (near_plane - far_plane);
    return r;
}

static inline mat4 mat4_ortho(float left, float right, float bottom, float top, float near_plane,
                              float far_plane)
{
    mat4 r = {{0}};
    r.m[0] = 2 / (right - left);
    r.m[5] = 2 / (top - bottom);
    r.m[10] = -2 / (far_plane - near_plane);
    r.m[12] = -(right + left) / (right - left);
    r.m[13] = -(top + bottom) / (top - bottom);
    r.m[14] = -(far_plane + near_plane) / (far_plane - near_plane);
    r.m[15] = 1;
    return r;
}

static inline vec3 mat4_transform_point(const mat4 *t, vec3 p)
{
    const float *a = t->m;
    return vec3_make(a[0] * p.x + a[4] * p.y + a[8] * p.z + a[12], a[1] * p.x + a[5] * p.y + a[9] * p.z + a[13],
                     a[2] * p.x + a[6] * p.y + a[10] * p.z + a[14]);
}

static inline mat4 mat4_look_at(vec3 eye, vec3 target, vec3 up)
{
    vec3 f = vec3_normalize(vec3_sub(target, eye));
    vec3 s = vec3_normalize(vec3_cross(f, up));
    vec3 u = vec3_cross(s, f);
    return (mat4){{s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0,
                   -vec3_dot(s, eye), -vec3_dot(u, eye), vec3_dot(f, eye), 1}};
}

/* Translation, then rotation about y, then uniform scale: the placement
 * every scene object needs. */
static inline mat4 mat4_placement(vec3 position, float yaw, float pitch, float scale)
{
    float cy = cosf(yaw), sy = sinf(yaw), cp = cosf(pitch), sp = sinf(pitch);
    return (mat4){{cy * scale, 0, -sy * scale, 0,
                   sy * sp * scale, cp * scale, cy * sp * scale, 0,
                   sy * cp * scale, -sp * scale, cy * cp * scale, 0,
                   position.x, position.y, position.z, 1}};
}

#endif
