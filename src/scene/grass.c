/* Frozen grass tufts: see grass.h for the manual. */
#include "scene/grass.h"

#include "gen/random.h"

/* Gravity on a shoot, m/s^2: weaker than free fall, since a stem carries
   itself; it bends the blades over without laying them flat. */
#define GRASS_GRAVITY 4.0f
/* Initial upward speed of a shoot, m/s: the blade grows 0.13..0.3 m tall. */
#define GRASS_RISE_MIN 0.9f
#define GRASS_RISE_MAX 1.6f
/* Largest initial sideways speed, m/s: how far a tuft fans out. */
#define GRASS_SPREAD 0.7f
/* Roots scatter over a small disc around the tuft's centre, m. */
#define GRASS_ROOT_SCATTER_M 0.04f
/* Blade width at the root, m. Hoar frost thickens the upper blade: it
   keeps most of its width to two thirds up (1 - along^2) and then
   narrows to the tip, so the white reaches the screen as more than a
   dot. */
#define GRASS_ROOT_WIDTH_M 0.018f
/* Normal = up * this + the ribbon's own normal, normalised. */
#define GRASS_NORMAL_UP_WEIGHT 2.0f
/* Colours: dark grey root, white frozen tip. */
#define GRASS_ROOT_R 0.15f
#define GRASS_ROOT_G 0.15f
#define GRASS_ROOT_B 0.17f
#define GRASS_TIP_R 0.97f
#define GRASS_TIP_G 0.98f
#define GRASS_TIP_B 1.00f
/* Per-tuft seeds of a field: the field seed plus the index times an odd
   constant (2^64 / golden ratio) spreads neighbouring tufts' streams. */
#define GRASS_TUFT_SEED_STEP 0x9e3779b97f4a7c15ull

bool grass_can_grow_at(const terrain *t, const ice_sheet *ice, float x, float z)
{
    if (x < -t->half_size_m || x > t->half_size_m || z < -t->half_size_m || z > t->half_size_m)
        return false;
    if (terrain_smooth_slope_at(t, x, z) >= GRASS_MAX_SMOOTH_SLOPE)
        return false;
    if (terrain_rockiness_at(t, x, z) >= GRASS_MAX_ROCKINESS)
        return false;
    if (!ice)
        return true;
    /* The spot and four points around it: a tuft is wider than a point,
       and none may poke out of the ice at a shore. */
    static const float around[5][2] = {{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int k = 0; k < 5; k++)
        if (ice_covers(ice, x + around[k][0] * GRASS_SHORE_MARGIN_M, z + around[k][1] * GRASS_SHORE_MARGIN_M))
            return false;
    return true;
}

int grass_place(const terrain *t, const ice_sheet *ice, uint64_t seed, grass_area area, int count,
                vec3 *positions_out)
{
    rng_state rng;
    rng_seed(&rng, seed);
    float radius = area.radius_m;
    bool whole_map = radius <= 0;
    if (whole_map) {
        area.centre_x = area.centre_z = 0;
        radius = t->half_size_m;
    }
    int placed = 0;
    long attempts = (long)count * GRASS_ATTEMPTS_PER_TUFT;
    while (placed < count && attempts-- > 0) {
        float dx = rng_float(&rng, -radius, radius), dz = rng_float(&rng, -radius, radius);
        if (!whole_map && dx * dx + dz * dz > radius * radius)
            continue;
        float x = area.centre_x + dx, z = area.centre_z + dz;
        if (grass_can_grow_at(t, ice, x, z))
            positions_out[placed++] = vec3_make(x, terrain_height_at(t, x, z), z);
    }
    return placed;
}

void grass_trace_shoot(vec3 root, vec3 velocity, vec3 path[GRASS_SEGMENTS + 1])
{
    path[0] = root;
    for (int k = 1; k <= GRASS_SEGMENTS; k++) {
        path[k] = vec3_add(path[k - 1], vec3_scale(velocity, GRASS_STEP_S));
        velocity.y -= GRASS_GRAVITY * GRASS_STEP_S;
    }
}

/* A uniform point in the disc of radius r, by rejection: no trigonometry,
   so the same seed gives the same tuft everywhere. */
static void grass_disc(rng_state *rng, float r, float *x, float *z)
{
    do {
        *x = rng_float(rng, -r, r);
        *z = rng_float(rng, -r, r);
    } while (*x * *x + *z * *z > r * r);
}

/* The blade whose vertices start at `first`, through every step-th spine
   point: a quad from each to the next, then a triangle to the tip. */
static void grass_blade_triangles(uint32_t first, int step, geometry *g)
{
    int k = 0;
    for (; k + step < GRASS_SEGMENTS; k += step) {
        uint32_t left = first + 2 * (uint32_t)k, right = left + 1, next = 2 * (uint32_t)step;
        geometry_triangle(g, left, right, right + next);
        geometry_triangle(g, left, right + next, left + next);
    }
    uint32_t last_left = first + 2 * (uint32_t)k;
    geometry_triangle(g, last_left, last_left + 1, first + 2 * GRASS_SEGMENTS);
}

static void grass_build_blade(rng_state *rng, vec3 position, geometry *g)
{
    float dx, dz, vx, vz;
    grass_disc(rng, GRASS_ROOT_SCATTER_M, &dx, &dz);
    grass_disc(rng, GRASS_SPREAD, &vx, &vz);
    vec3 velocity = vec3_make(vx, rng_float(rng, GRASS_RISE_MIN, GRASS_RISE_MAX), vz);
    vec3 spine[GRASS_SEGMENTS + 1];
    grass_trace_shoot(vec3_make(position.x + dx, position.y, position.z + dz), velocity, spine);

    /* The ribbon spreads across the direction the shoot leans to; a shoot
       that went straight up takes any horizontal side. */
    vec3 side = vec3_make(-vz, 0, vx);
    side = vec3_length(side) > 1e-4f ? vec3_normalize(side) : vec3_make(1, 0, 0);
    uint32_t first = (uint32_t)g->vertex_count;
    for (int k = 0; k <= GRASS_SEGMENTS; k++) {
        float along = (float)k / GRASS_SEGMENTS;
        vec3 tangent = vec3_sub(spine[k < GRASS_SEGMENTS ? k + 1 : k], spine[k < GRASS_SEGMENTS ? k : k - 1]);
        vec3 face = vec3_normalize(vec3_cross(side, tangent));
        if (face.y < 0)
            face = vec3_scale(face, -1);
        vec3 normal = vec3_normalize(vec3_add(face, vec3_make(0, GRASS_NORMAL_UP_WEIGHT, 0)));
        /* Dark at the root, hoar frost on the upper blade (1 - (1 - a)^2:
           mostly white from half-way up), not only at its last point: the
           ribbon narrows to nothing at the tip, so a linear blend would
           leave a dark speck with a white dot. */
        float bare = 1 - along;
        float frost = 1 - bare * bare;
        float color[4] = {GRASS_ROOT_R + (GRASS_TIP_R - GRASS_ROOT_R) * frost,
                          GRASS_ROOT_G + (GRASS_TIP_G - GRASS_ROOT_G) * frost,
                          GRASS_ROOT_B + (GRASS_TIP_B - GRASS_ROOT_B) * frost, 1};
        if (k == GRASS_SEGMENTS) {
            geometry_vertex_uv(g, spine[k], normal, color, 0.5f, 1);
            break;
        }
        vec3 half_width = vec3_scale(side, GRASS_ROOT_WIDTH_M * 0.5f * (1 - along * along));
        geometry_vertex_uv(g, vec3_sub(spine[k], half_width), normal, color, 0, along);
        geometry_vertex_uv(g, vec3_add(spine[k], half_width), normal, color, 1, along);
    }
    grass_blade_triangles(first, 1, g);
}

void grass_build_tuft(uint64_t seed, vec3 position, geometry *g)
{
    rng_state rng;
    rng_seed(&rng, seed);
    for (int blade = 0; blade < GRASS_BLADES_PER_TUFT; blade++)
        grass_build_blade(&rng, position, g);
}

void grass_build_field(const vec3 *positions, int count, uint64_t seed, geometry *g)
{
    for (int k = 0; k < count; k++)
        grass_build_tuft(seed + (uint64_t)k * GRASS_TUFT_SEED_STEP, positions[k], g);
}

void grass_build_coarse(uint32_t first_vertex, int count, int step, geometry *g)
{
    for (int blade = 0; blade < count * GRASS_BLADES_PER_TUFT; blade++)
        grass_blade_triangles(first_vertex + (uint32_t)(blade * GRASS_VERTICES_PER_BLADE), step, g);
}
