/* The aircraft: see plane.h for the manual.
 *
 * Every part is described for a 9 m span in metres and scaled at the end.
 * Parts that cross x = 0 are built as their left half (x >= 0) and
 * mirrored, so the symmetry is exact by construction; parts off the
 * centre line are built whole on the left and mirrored to the right. */
#include "scene/plane.h"

#include <stdbool.h>

/* ---------------------------------------------------------------- tuning */
#define PLANE_REFERENCE_SPAN_M 9.0f

static const float plane_default_body[4] = {0.92f, 0.92f, 0.90f, 1};
static const float plane_default_stripe[4] = {0.72f, 0.06f, 0.05f, 1};
static const float plane_glass[4] = {0.10f, 0.15f, 0.22f, 1};
static const float plane_blade[4] = {0.10f, 0.10f, 0.11f, 1};
static const float plane_blade_tip[4] = {0.95f, 0.78f, 0.10f, 1};

/* Propeller blades are pitched by a fixed 20 degrees (cosine and sine,
   as constants so no libm call decides the shape). */
#define PLANE_BLADE_PITCH_COS 0.9396926f
#define PLANE_BLADE_PITCH_SIN 0.3420201f

/* ---------------------------------------------------------------- faces */

/* Every face can have a twin: the body's right half is its left half
   mirrored in x (which turns the winding round), the second propeller
   blade is the first turned half a revolution about z. */
typedef struct plane_twin {
    bool exists;
    bool mirrors;
    vec3 sign; /* the twin's corner is the corner times this */
} plane_twin;

static const plane_twin plane_no_twin = {false, false, {1, 1, 1}};
static const plane_twin plane_mirror_twin = {true, true, {-1, 1, 1}};
static const plane_twin plane_turned_twin = {true, false, {-1, -1, 1}};

typedef struct plane_builder {
    geometry *g;
    float scale;
    plane_twin twin;
    const float *body, *stripe;
} plane_builder;

static void plane_emit(const plane_builder *b, const vec3 corner[3], vec3 sign, bool swap,
                       const float color[4])
{
    vec3 p[3];
    for (int k = 0; k < 3; k++) {
        vec3 c = corner[swap && k ? 3 - k : k];
        p[k] = vec3_make(c.x * sign.x * b->scale, c.y * sign.y * b->scale, c.z * sign.z * b->scale);
    }
    vec3 normal = vec3_normalize(vec3_cross(vec3_sub(p[1], p[0]), vec3_sub(p[2], p[0])));
    uint32_t first = (uint32_t)b->g->vertex_count;
    for (int k = 0; k < 3; k++)
        geometry_vertex(b->g, p[k], normal, color);
    geometry_triangle(b->g, first, first + 1, first + 2);
}

/* One flat triangle facing away from `inside` (a point within the part),
   and its twin. Orienting against a point keeps every table free of
   winding rules. */
static void plane_face(const plane_builder *b, vec3 p0, vec3 p1, vec3 p2, vec3 inside, const float color[4])
{
    const vec3 corner[3] = {p0, p1, p2};
    vec3 centre = vec3_scale(vec3_add(vec3_add(p0, p1), p2), 1.0f / 3);
    bool inwards = vec3_dot(vec3_cross(vec3_sub(p1, p0), vec3_sub(p2, p0)), vec3_sub(centre, inside)) < 0;
    plane_emit(b, corner, plane_no_twin.sign, inwards, color);
    if (b->twin.exists)
        plane_emit(b, corner, b->twin.sign, inwards != b->twin.mirrors, color);
}

/* Rings are open lists of points; a closed outline repeats its first
   point at the end. */
#define PLANE_MAX_RING 13

/* Quads between two rings of count points; quad i, between points i and
   i + 1, is painted colors[i]. */
static void plane_loft(const plane_builder *b, const vec3 *inner, const vec3 *outer, int count, vec3 inside,
                       const float *const *colors)
{
    for (int i = 0; i + 1 < count; i++) {
        plane_face(b, inner[i], inner[i + 1], outer[i + 1], inside, colors[i]);
        plane_face(b, inner[i], outer[i + 1], outer[i], inside, colors[i]);
    }
}

/* Triangles from apex to each pair of neighbouring ring points. */
static void plane_fan(const plane_builder *b, vec3 apex, const vec3 *ring, int count, vec3 inside,
                      const float *const *colors)
{
    for (int i = 0; i + 1 < count; i++)
        plane_face(b, apex, ring[i], ring[i + 1], inside, colors[i]);
}

static void plane_fill(const float **colors, const float *color)
{
    for (int i = 0; i < PLANE_MAX_RING; i++)
        colors[i] = color;
}

/* ---------------------------------------------------------------- lofted bodies
   Bodies along z (fuselage, wheel fairings, spinner) are elliptical rings
   through stations. Ring point k sits at -90 + 30k degrees, from the
   bottom up the left side (points 0..6) and on down the right (6..12). */
#define PLANE_RING_POINTS 13
#define PLANE_HALF_RING_POINTS 7
#define PLANE_SIN60 0.8660254f
static const float plane_ring[PLANE_RING_POINTS][2] = {
    {0, -1}, {0.5f, -PLANE_SIN60},  {PLANE_SIN60, -0.5f},
    {1, 0},  {PLANE_SIN60, 0.5f},   {0.5f, PLANE_SIN60},
    {0, 1},  {-0.5f, PLANE_SIN60},  {-PLANE_SIN60, 0.5f},
    {-1, 0}, {-PLANE_SIN60, -0.5f}, {-0.5f, -PLANE_SIN60},
    {0, -1},
};

typedef struct plane_station {
    float z, y, half_width, half_height;
} plane_station;

typedef struct plane_body {
    vec3 centre; /* the stations are relative to this */
    const plane_station *stations;
    int station_count;            /* listed nose first */
    float nose_bulge, tail_bulge; /* how far the end caps stand out */
    int ring_step;                /* 1: every ring point; 2: every other (small parts) */
} plane_body;

/* Paint of the quad between stations segment and segment + 1 (the nose
   cap is segment -1, the tail cap the last station) starting at ring
   point k. */
typedef const float *(*plane_paint_fn)(const plane_builder *b, int segment, int k);

static vec3 plane_station_centre(const plane_body *body, int s)
{
    const plane_station *st = &body->stations[s];
    return vec3_add(body->centre, vec3_make(0, st->y, st->z));
}

/* Writes station s's ring and returns its point count. */
static int plane_body_ring(const plane_builder *b, const plane_body *body, int s, vec3 *ring)
{
    /* A body on the mirror plane is built as its left half. */
    bool half = b->twin.mirrors && body->centre.x == 0;
    int points = half ? PLANE_HALF_RING_POINTS : PLANE_RING_POINTS, count = 0;
    const plane_station *st = &body->stations[s];
    for (int k = 0; k < points; k += body->ring_step)
        ring[count++] =
            vec3_add(plane_station_centre(body, s),
                     vec3_make(st->half_width * plane_ring[k][0], st->half_height * plane_ring[k][1], 0));
    return count;
}

static void plane_body_paint(const plane_builder *b, const plane_body *body, plane_paint_fn paint,
                             int segment, const float **colors)
{
    for (int i = 0; i < PLANE_MAX_RING; i++)
        colors[i] = paint(b, segment, i * body->ring_step);
}

static void plane_lofted_body(const plane_builder *b, const plane_body *body, plane_paint_fn paint)
{
    vec3 inner[PLANE_MAX_RING], outer[PLANE_MAX_RING];
    const float *colors[PLANE_MAX_RING];
    int last = body->station_count - 1, count = plane_body_ring(b, body, 0, inner);
    vec3 nose = vec3_add(plane_station_centre(body, 0), vec3_make(0, 0, body->nose_bulge));
    plane_body_paint(b, body, paint, -1, colors);
    plane_fan(b, nose, inner, count, plane_station_centre(body, 0), colors);
    for (int s = 0; s < last; s++) {
        plane_body_ring(b, body, s + 1, outer);
        plane_body_paint(b, body, paint, s, colors);
        plane_loft(b, inner, outer, count,
                   vec3_lerp(plane_station_centre(body, s), plane_station_centre(body, s + 1), 0.5f), colors);
        for (int i = 0; i < count; i++)
            inner[i] = outer[i];
    }
    vec3 tail = vec3_add(plane_station_centre(body, last), vec3_make(0, 0, -body->tail_bulge));
    plane_body_paint(b, body, paint, last, colors);
    plane_fan(b, tail, inner, count, plane_station_centre(body, last), colors);
}

/* Fuselage: nose (cowling) at +z, tail at -z; the cabin rises behind the
   cowling so the windscreen slopes. */
static const plane_station plane_fuselage_stations[] = {
    {2.30f, -0.05f, 0.24f, 0.24f},                                /* cowling front */
    {2.05f, -0.02f, 0.46f, 0.44f}, {1.20f, 0.00f, 0.56f, 0.52f},  /* firewall, windscreen foot */
    {0.40f, 0.20f, 0.60f, 0.75f},                                 /* cabin */
    {-0.80f, 0.15f, 0.56f, 0.68f},                                /* rear of the cabin */
    {-2.40f, 0.12f, 0.32f, 0.38f}, {-4.30f, 0.28f, 0.09f, 0.14f}, /* tail cone */
};
#define PLANE_NOSE_BULGE_M 0.08f
#define PLANE_TAIL_BULGE_M 0.10f
/* Segments by the station they start at, quads by their first ring point
   (0 at the bottom, 5 at the top). */
#define PLANE_COWLING_SEGMENT 0
#define PLANE_WINDSCREEN_SEGMENT 2
#define PLANE_SIDE_WINDOW_SEGMENT 3
#define PLANE_STRIPE_QUAD 3 /* just above the widest line */
#define PLANE_SIDE_WINDOW_QUAD 4
#define PLANE_WINDSCREEN_FIRST_QUAD 4

static const float *plane_fuselage_paint(const plane_builder *b, int segment, int k)
{
    if (segment <= PLANE_COWLING_SEGMENT)
        return b->stripe;
    if (segment == PLANE_WINDSCREEN_SEGMENT && k >= PLANE_WINDSCREEN_FIRST_QUAD)
        return plane_glass;
    if (segment == PLANE_SIDE_WINDOW_SEGMENT && k == PLANE_SIDE_WINDOW_QUAD)
        return plane_glass;
    return k == PLANE_STRIPE_QUAD ? b->stripe : b->body;
}

static const float *plane_stripe_paint(const plane_builder *b, int segment, int k)
{
    return b->stripe;
}

/* Wheel fairings ("spats"), around the wheel's centre. */
static const plane_station plane_fairing_stations[] = {
    {0.42f, 0.02f, 0.05f, 0.06f},
    {0.20f, 0.00f, 0.12f, 0.17f},
    {-0.25f, 0.01f, 0.10f, 0.14f},
    {-0.50f, 0.04f, 0.03f, 0.04f},
};
#define PLANE_FAIRING_BULGE_M 0.05f
static const vec3 plane_main_wheel = {1.30f, -1.02f, 0.20f};
static const vec3 plane_nose_wheel = {0.0f, -1.00f, 1.85f};

/* ---------------------------------------------------------------- flying surfaces
   A surface is lofted from root to tip through sections of an aerofoil.
   Horizontal surfaces (wings, tailplane) run along x from the root at
   x = 0, so the mirror twin joins them into one closed surface; the fin is
   vertical and runs along y, and its aerofoil is its left half only. */
typedef struct plane_foil {
    float span;   /* x of a horizontal section, y of a vertical one */
    float offset; /* y of a horizontal section, x of a vertical one */
    float leading_z;
    float chord;
    float thickness;
} plane_foil;

typedef struct plane_surface {
    plane_foil root, tip;
    bool vertical;
    const float (*profile)[2]; /* (back along the chord, up) as fractions */
    int profile_points;        /* horizontal profiles are closed: they repeat their first point */
} plane_surface;

/* Leading edge first; convex, so an end cap is a fan from its first point. */
static const float plane_wing_profile[][2] = {
    {0, 0},          {0.08f, 0.55f}, {0.3f, 1},       {0.65f, 0.65f}, {1, 0},
    {0.65f, -0.17f}, {0.3f, -0.3f},  {0.08f, -0.25f}, {0, 0},
};
static const float plane_tail_profile[][2] = {
    {0, 0}, {0.1f, 0.7f}, {0.3f, 1}, {0.65f, 0.6f}, {1, 0}, {0.65f, -0.6f}, {0.3f, -1}, {0.1f, -0.7f}, {0, 0},
};
static const float plane_fin_profile[][2] = {{0, 0}, {0.15f, 0.8f}, {0.4f, 1}, {0.75f, 0.5f}, {1, 0}};
#define PLANE_COUNT(array) ((int)(sizeof(array) / sizeof((array)[0])))

/* The coloured tip begins this far out along the span. */
#define PLANE_TIP_PAINT_FROM 0.86f
/* A point inside every section: this far back along the chord. */
#define PLANE_INSIDE_CHORD 0.35f

static const plane_surface plane_wing = {
    .root = {0.0f, -0.36f, 0.45f, 1.60f, 0.22f},
    .tip = {4.5f, -0.045f, 0.30f, 1.10f, 0.12f}, /* 4 degrees of dihedral */
    .profile = plane_wing_profile,
    .profile_points = PLANE_COUNT(plane_wing_profile),
};
static const plane_surface plane_tailplane = {
    .root = {0.0f, 0.30f, -3.70f, 0.85f, 0.045f},
    .tip = {1.65f, 0.33f, -3.95f, 0.55f, 0.03f},
    .profile = plane_tail_profile,
    .profile_points = PLANE_COUNT(plane_tail_profile),
};
static const plane_surface plane_fin = {
    .root = {0.30f, 0.0f, -3.05f, 1.45f, 0.07f},
    .tip = {1.55f, 0.0f, -3.95f, 0.65f, 0.045f},
    .vertical = true,
    .profile = plane_fin_profile,
    .profile_points = PLANE_COUNT(plane_fin_profile),
};

/* The section `along` (0 root .. 1 tip) of the way out, as a ring. */
static void plane_foil_ring(const plane_surface *surface, float along, vec3 *ring, vec3 *inside)
{
    const plane_foil *r = &surface->root, *t = &surface->tip;
    float span = r->span + (t->span - r->span) * along, offset = r->offset + (t->offset - r->offset) * along;
    float leading_z = r->leading_z + (t->leading_z - r->leading_z) * along;
    float chord = r->chord + (t->chord - r->chord) * along;
    float thickness = r->thickness + (t->thickness - r->thickness) * along;
    for (int i = 0; i <= surface->profile_points; i++) {
        /* The extra point past the profile is the one inside. */
        bool centre = i == surface->profile_points;
        float back = centre ? PLANE_INSIDE_CHORD : surface->profile[i][0],
              up = centre ? 0 : surface->profile[i][1];
        float z = leading_z - chord * back, across = offset + thickness * up;
        vec3 p = surface->vertical ? vec3_make(across, span, z) : vec3_make(span, across, z);
        if (centre)
            *inside = p;
        else
            ring[i] = p;
    }
}

static void plane_flying_surface(const plane_builder *b, const plane_surface *surface)
{
    const float sections[] = {0, PLANE_TIP_PAINT_FROM, 1};
    vec3 rings[3][PLANE_MAX_RING], inside[3];
    const float *body[PLANE_MAX_RING], *stripe[PLANE_MAX_RING];
    plane_fill(body, b->body);
    plane_fill(stripe, b->stripe);
    for (int s = 0; s < PLANE_COUNT(sections); s++)
        plane_foil_ring(surface, sections[s], rings[s], &inside[s]);
    int count = surface->profile_points;
    plane_loft(b, rings[0], rings[1], count, vec3_lerp(inside[0], inside[1], 0.5f), body);
    plane_loft(b, rings[1], rings[2], count, vec3_lerp(inside[1], inside[2], 0.5f), stripe);
    /* The profile is convex: a cap is a fan from its leading edge over the
       other points (a closed profile's repeated first point excluded). A
       horizontal surface's root meets its mirror twin; only the fin's root
       needs a cap. */
    int fan = surface->vertical ? count - 1 : count - 2;
    plane_fan(b, rings[2][0], rings[2] + 1, fan, inside[1], stripe);
    if (surface->vertical)
        plane_fan(b, rings[0][0], rings[0] + 1, fan, inside[1], body);
}

/* ---------------------------------------------------------------- struts and blades
   Both are boxes lofted between rectangles; a ring is the four corners
   and the first again. */
#define PLANE_BOX_RING 5
static const float plane_box_corner[PLANE_BOX_RING][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};

typedef struct plane_strut {
    vec3 top, bottom;
    float half_width, half_depth; /* across x and along z */
} plane_strut;

static const plane_strut plane_struts[] = {
    {{1.30f, -0.40f, 0.15f}, {1.30f, -0.90f, 0.20f}, 0.035f, 0.08f}, /* main gear leg */
    {{0.06f, -0.40f, 1.90f}, {0.06f, -0.88f, 1.85f}, 0.025f, 0.05f}, /* one side of the nose fork */
};

static void plane_build_strut(const plane_builder *b, const plane_strut *strut)
{
    vec3 top[PLANE_BOX_RING], bottom[PLANE_BOX_RING];
    const float *colors[PLANE_MAX_RING];
    plane_fill(colors, b->body);
    for (int k = 0; k < PLANE_BOX_RING; k++) {
        vec3 offset = vec3_make(plane_box_corner[k][0] * strut->half_width, 0,
                                plane_box_corner[k][1] * strut->half_depth);
        top[k] = vec3_add(strut->top, offset);
        bottom[k] = vec3_add(strut->bottom, offset);
    }
    plane_loft(b, top, bottom, PLANE_BOX_RING, vec3_lerp(strut->top, strut->bottom, 0.5f), colors);
}

/* ---------------------------------------------------------------- the aircraft */

static plane_builder plane_builder_for(const plane_desc *desc, geometry *g, plane_twin twin)
{
    return (plane_builder){
        .g = g,
        .scale = (desc->wingspan > 0 ? desc->wingspan : PLANE_REFERENCE_SPAN_M) / PLANE_REFERENCE_SPAN_M,
        .twin = twin,
        .body = desc->body_color[3] > 0 ? desc->body_color : plane_default_body,
        .stripe = desc->stripe_color[3] > 0 ? desc->stripe_color : plane_default_stripe,
    };
}

void plane_build_geometry(const plane_desc *desc, geometry *g)
{
    plane_builder b = plane_builder_for(desc, g, plane_mirror_twin);
    const plane_body fuselage = {
        {0, 0, 0},          plane_fuselage_stations, PLANE_COUNT(plane_fuselage_stations),
        PLANE_NOSE_BULGE_M, PLANE_TAIL_BULGE_M,      1};
    plane_lofted_body(&b, &fuselage, plane_fuselage_paint);
    plane_flying_surface(&b, &plane_wing);
    plane_flying_surface(&b, &plane_tailplane);
    plane_flying_surface(&b, &plane_fin);
    const vec3 wheels[] = {plane_main_wheel, plane_nose_wheel};
    for (int w = 0; w < PLANE_COUNT(wheels); w++) {
        const plane_body fairing = {wheels[w],
                                    plane_fairing_stations,
                                    PLANE_COUNT(plane_fairing_stations),
                                    PLANE_FAIRING_BULGE_M,
                                    PLANE_FAIRING_BULGE_M,
                                    2};
        plane_lofted_body(&b, &fairing, plane_stripe_paint);
    }
    for (int s = 0; s < PLANE_COUNT(plane_struts); s++)
        plane_build_strut(&b, &plane_struts[s]);
}

/* ---------------------------------------------------------------- propeller */
/* The spinner: one station, capped by a pointed nose and a flat back. */
static const plane_station plane_spinner_station = {0, 0, 0.17f, 0.17f};
#define PLANE_SPINNER_LENGTH_M 0.30f
#define PLANE_SPINNER_BACK_M 0.03f
#define PLANE_BLADE_Z_M 0.08f /* blades cross the spinner here */
#define PLANE_BLADE_TIP_PAINT_FROM 0.85f

typedef struct plane_blade_section {
    float radius, chord, thickness;
} plane_blade_section;

static const plane_blade_section plane_blade_root = {0.12f, 0.17f, 0.035f};
static const plane_blade_section plane_blade_end = {0.92f, 0.10f, 0.02f};

static void plane_blade_ring(float along, vec3 *ring)
{
    const plane_blade_section *r = &plane_blade_root, *t = &plane_blade_end;
    float radius = r->radius + (t->radius - r->radius) * along;
    float chord = r->chord + (t->chord - r->chord) * along;
    float thickness = r->thickness + (t->thickness - r->thickness) * along;
    for (int k = 0; k < PLANE_BOX_RING; k++) {
        float across = 0.5f * plane_box_corner[k][0] * chord,
              depth = 0.5f * plane_box_corner[k][1] * thickness;
        ring[k] = vec3_make(across * PLANE_BLADE_PITCH_COS - depth * PLANE_BLADE_PITCH_SIN, radius,
                            PLANE_BLADE_Z_M + across * PLANE_BLADE_PITCH_SIN + depth * PLANE_BLADE_PITCH_COS);
    }
}

void plane_build_propeller(const plane_desc *desc, geometry *g)
{
    plane_builder b = plane_builder_for(desc, g, plane_no_twin);
    const plane_body spinner = {
        {0, 0, 0}, &plane_spinner_station, 1, PLANE_SPINNER_LENGTH_M, PLANE_SPINNER_BACK_M, 1};
    plane_lofted_body(&b, &spinner, plane_stripe_paint);

    b.twin = plane_turned_twin;
    const float sections[] = {0, PLANE_BLADE_TIP_PAINT_FROM, 1};
    vec3 rings[3][PLANE_BOX_RING];
    const float *blade[PLANE_MAX_RING], *tip[PLANE_MAX_RING];
    plane_fill(blade, plane_blade);
    plane_fill(tip, plane_blade_tip);
    for (int s = 0; s < PLANE_COUNT(sections); s++)
        plane_blade_ring(sections[s], rings[s]);
    /* Opposite corners' midpoint is the blade's axis. */
    vec3 axis_mid[2];
    for (int s = 0; s < 2; s++)
        axis_mid[s] = vec3_scale(
            vec3_add(vec3_add(rings[s][0], rings[s][2]), vec3_add(rings[s + 1][0], rings[s + 1][2])), 0.25f);
    plane_loft(&b, rings[0], rings[1], PLANE_BOX_RING, axis_mid[0], blade);
    plane_loft(&b, rings[1], rings[2], PLANE_BOX_RING, axis_mid[1], tip);
    plane_fan(&b, rings[2][0], rings[2] + 1, PLANE_BOX_RING - 2, axis_mid[1], tip);
}

/* ---------------------------------------------------------------- anchors */
static const plane_anchors plane_reference_anchors = {
    .propeller_pivot = {0, -0.05f, 2.34f}, /* just ahead of the cowling's nose */
    .engine = {0, -0.44f, 1.95f},          /* exhaust under the cowling */
    .door = {0.59f, 0.25f, 0.0f},          /* left cabin side, above the wing root */
    .door_outward = {1, 0, 0},
};

plane_anchors plane_anchor_points(const plane_desc *desc)
{
    float scale = (desc->wingspan > 0 ? desc->wingspan : PLANE_REFERENCE_SPAN_M) / PLANE_REFERENCE_SPAN_M;
    plane_anchors a = plane_reference_anchors;
    a.propeller_pivot = vec3_scale(a.propeller_pivot, scale);
    a.engine = vec3_scale(a.engine, scale);
    a.door = vec3_scale(a.door, scale);
    return a;
}
