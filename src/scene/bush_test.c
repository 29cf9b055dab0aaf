/* Tests for the bush skeletons and tubes (bush.h). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "scene/mesh_test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/bush.h"

#define SEED_COUNT 12
/* Float rounding allowed when re-measuring a distance in the test. */
#define DISTANCE_TOLERANCE 1e-5f
#define UNIT_TOLERANCE 1e-4f
/* Two bushes count as different when some joint moved by this much. */
#define VISIBLY_DIFFERENT_M 0.01f
#define NO_GRAVITY -1.0f

static bush *make_bush(const bush_desc *desc)
{
    bush *shrub = malloc(sizeof *shrub);
    assert_non_null(shrub);
    bush_generate(desc, shrub);
    return shrub;
}

static float distance_to_segment(vec3 point, vec3 start, vec3 end)
{
    vec3 segment = vec3_sub(end, start);
    float t = vec3_dot(vec3_sub(point, start), segment) / vec3_dot(segment, segment);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return vec3_length(vec3_sub(point, vec3_lerp(start, end, t)));
}

static float largest_joint_move(const bush *a, const bush *b)
{
    float largest = 0;
    for (int i = 0; i < a->branch_count; i++)
        for (int k = 0; k < a->joint_count; k++) {
            float moved = vec3_length(vec3_sub(a->branches[i].joints[k], b->branches[i].joints[k]));
            largest = moved > largest ? moved : largest;
        }
    return largest;
}

static void bush_branches_start_on_joints_of_earlier_branches(void **state)
{
    for (uint64_t seed = 0; seed < SEED_COUNT; seed++) {
        bush *shrub = make_bush(&(bush_desc){.branch_count = 40, .joint_count = 7, .seed = seed});
        assert_int_equal(shrub->branch_count, 40);
        assert_int_equal(shrub->branches[0].parent, -1);
        vec3 origin = {0, 0, 0};
        assert_memory_equal(&shrub->branches[0].joints[0], &origin, sizeof origin);
        for (int b = 1; b < shrub->branch_count; b++) {
            const bush_branch *branch = &shrub->branches[b];
            assert_in_range(branch->parent, 0, b - 1);
            assert_in_range(branch->parent_joint, 0, shrub->joint_count - 1);
            const bush_branch *parent = &shrub->branches[branch->parent];
            assert_int_equal(branch->depth, parent->depth + 1);
            /* Exactly: bit for bit, so the tubes join without a gap. */
            assert_memory_equal(&branch->joints[0], &parent->joints[branch->parent_joint], sizeof(vec3));
        }
        free(shrub);
    }
}

static void bush_joints_stay_within_radius_of_their_segment(void **state)
{
    const float radii[] = {0.05f, 0.12f, 0.3f};
    for (size_t r = 0; r < sizeof radii / sizeof radii[0]; r++) {
        float farthest_ratio = 0;
        for (uint64_t seed = 0; seed < SEED_COUNT; seed++) {
            bush *shrub = make_bush(&(bush_desc){.radius = radii[r], .gravity = NO_GRAVITY, .seed = seed});
            for (int b = 0; b < shrub->branch_count; b++) {
                const bush_branch *branch = &shrub->branches[b];
                vec3 start = branch->joints[0];
                float limit = radii[r] * vec3_length(vec3_sub(branch->target, start));
                for (int k = 0; k < shrub->joint_count; k++) {
                    float distance = distance_to_segment(branch->joints[k], start, branch->target);
                    if (distance > limit + DISTANCE_TOLERANCE)
                        fail_msg("seed %u branch %d joint %d is %g m off its segment, limit %g",
                                 (unsigned)seed, b, k, distance, limit);
                    farthest_ratio = fmaxf(farthest_ratio, distance / limit);
                }
            }
            free(shrub);
        }
        /* Branches must actually wander, not run straight to their target. */
        assert_true(farthest_ratio > 0.5f);
    }
}

static void bush_gravity_sags_more_towards_the_tips(void **state)
{
    for (uint64_t seed = 0; seed < SEED_COUNT; seed++) {
        bush *straight = make_bush(&(bush_desc){.gravity = NO_GRAVITY, .seed = seed});
        bush *sagging = make_bush(&(bush_desc){.gravity = 0.5f, .seed = seed});
        for (int b = 0; b < straight->branch_count; b++) {
            float previous_drop = -1;
            for (int k = 0; k < straight->joint_count; k++) {
                vec3 free_joint = straight->branches[b].joints[k];
                vec3 pulled_joint = sagging->branches[b].joints[k];
                /* Gravity pulls straight down: only y changes. */
                assert_float_equal(free_joint.x, pulled_joint.x, DISTANCE_TOLERANCE);
                assert_float_equal(free_joint.z, pulled_joint.z, DISTANCE_TOLERANCE);
                float drop = free_joint.y - pulled_joint.y;
                if (drop < previous_drop - DISTANCE_TOLERANCE)
                    fail_msg("seed %u branch %d: joint %d drops %g m, joint %d before it %g m",
                             (unsigned)seed, b, k, drop, k - 1, previous_drop);
                previous_drop = drop;
            }
            float root_drop = straight->branches[b].joints[0].y - sagging->branches[b].joints[0].y;
            assert_true(previous_drop > root_drop + 0.001f);
        }
        free(straight);
        free(sagging);
    }
}

static void bush_different_seeds_give_different_bushes(void **state)
{
    bush *shrubs[SEED_COUNT];
    for (int s = 0; s < SEED_COUNT; s++)
        shrubs[s] = make_bush(&(bush_desc){.seed = (uint64_t)s * 7919});
    for (int a = 0; a < SEED_COUNT; a++)
        for (int b = a + 1; b < SEED_COUNT; b++)
            if (largest_joint_move(shrubs[a], shrubs[b]) < VISIBLY_DIFFERENT_M)
                fail_msg("seeds %d and %d grew the same bush", a * 7919, b * 7919);
    for (int s = 0; s < SEED_COUNT; s++)
        free(shrubs[s]);
}

static void bush_same_seed_gives_the_same_bush(void **state)
{
    bush_desc desc = {.branch_count = 30, .joint_count = 9, .seed = 0xB05C};
    bush *first = calloc(1, sizeof *first);
    bush *second = malloc(sizeof *second);
    assert_non_null(first);
    assert_non_null(second);
    memset(second, 0xA5, sizeof *second); /* stale memory must not leak in */
    bush_generate(&desc, first);
    bush_generate(&desc, second);
    assert_int_equal(first->branch_count, second->branch_count);
    for (int b = 0; b < first->branch_count; b++) {
        const bush_branch *x = &first->branches[b], *y = &second->branches[b];
        assert_int_equal(x->parent, y->parent);
        assert_int_equal(x->parent_joint, y->parent_joint);
        assert_memory_equal(x->joints, y->joints, sizeof(vec3) * (size_t)first->joint_count);
        assert_memory_equal(x->joint_radius, y->joint_radius, sizeof(float) * (size_t)first->joint_count);
    }
    free(first);
    free(second);
}

static void bush_tubes_thin_towards_tips_and_later_branches(void **state)
{
    bush *shrub = make_bush(&(bush_desc){.thickness = 0.04f, .seed = 5});
    assert_float_equal(shrub->branches[0].joint_radius[0], 0.04f, 1e-7f);
    for (int b = 0; b < shrub->branch_count; b++) {
        const bush_branch *branch = &shrub->branches[b];
        for (int k = 1; k < shrub->joint_count; k++)
            assert_true(branch->joint_radius[k] < branch->joint_radius[k - 1]);
        if (b > 0)
            assert_true(branch->joint_radius[0] <
                        shrub->branches[branch->parent].joint_radius[branch->parent_joint]);
    }
    free(shrub);
}

static void bush_skeleton_grows_down_as_lightning(void **state)
{
    bush *bolt = make_bush(&(bush_desc){.joint_count = 24,
                                        .spread = 50,
                                        .radius = 0.25f,
                                        .gravity = NO_GRAVITY,
                                        .direction = {0, -1, 0},
                                        .seed = 9});
    float lowest = 0;
    for (int b = 0; b < bolt->branch_count; b++)
        for (int k = 0; k < bolt->joint_count; k++) {
            assert_true(bolt->branches[b].joints[k].y < 5.0f); /* barely above the cloud */
            lowest = fminf(lowest, bolt->branches[b].joints[k].y);
        }
    assert_true(lowest < -30.0f);
    free(bolt);
}

typedef test_mesh mesh;

static mesh build_mesh(const bush *shrub)
{
    geometry counting = geometry_make(0, 0, 0, 0);
    bush_build_geometry(shrub, &counting);
    mesh m = test_mesh_sized(&counting, 0, 0);
    bush_build_geometry(shrub, &m.g);
    test_mesh_check_filled(&m, &counting, 0, 0);
    return m;
}

static vec3 vertex_position(const gfx_vertex *v)
{
    return vec3_make(v->position[0], v->position[1], v->position[2]);
}
static vec3 vertex_normal(const gfx_vertex *v)
{
    return vec3_make(v->normal[0], v->normal[1], v->normal[2]);
}

static void bush_geometry_is_finite_and_fits_the_skeleton(void **state)
{
    for (uint64_t seed = 0; seed < SEED_COUNT; seed++) {
        bush *shrub = make_bush(&(bush_desc){.seed = seed});
        mesh m = build_mesh(shrub);

        vec3 skeleton_min = {INFINITY, INFINITY, INFINITY}, skeleton_max = {-INFINITY, -INFINITY, -INFINITY};
        float thickest = 0;
        for (int b = 0; b < shrub->branch_count; b++)
            for (int k = 0; k < shrub->joint_count; k++) {
                vec3 p = shrub->branches[b].joints[k];
                skeleton_min = vec3_make(fminf(skeleton_min.x, p.x), fminf(skeleton_min.y, p.y),
                                         fminf(skeleton_min.z, p.z));
                skeleton_max = vec3_make(fmaxf(skeleton_max.x, p.x), fmaxf(skeleton_max.y, p.y),
                                         fmaxf(skeleton_max.z, p.z));
                thickest = fmaxf(thickest, shrub->branches[b].joint_radius[k]);
            }

        float mesh_min[3] = {INFINITY, INFINITY, INFINITY}, mesh_max[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (int i = 0; i < m.g.vertex_count; i++) {
            const gfx_vertex *v = &m.vertices[i];
            for (int c = 0; c < 3; c++) {
                assert_true(isfinite(v->position[c]));
                mesh_min[c] = fminf(mesh_min[c], v->position[c]);
                mesh_max[c] = fmaxf(mesh_max[c], v->position[c]);
            }
            assert_float_equal(vec3_length(vertex_normal(v)), 1.0f, UNIT_TOLERANCE);
            for (int c = 0; c < 4; c++)
                assert_true(v->color[c] >= 0 && v->color[c] <= 1);
        }
        const float lo[3] = {skeleton_min.x, skeleton_min.y, skeleton_min.z};
        const float hi[3] = {skeleton_max.x, skeleton_max.y, skeleton_max.z};
        for (int c = 0; c < 3; c++) {
            /* The tubes wrap the joints: never smaller than the skeleton,
               never larger by more than the thickest tube. */
            assert_true(mesh_min[c] <= lo[c] + DISTANCE_TOLERANCE);
            assert_true(mesh_max[c] >= hi[c] - DISTANCE_TOLERANCE);
            assert_true(mesh_min[c] >= lo[c] - thickest - DISTANCE_TOLERANCE);
            assert_true(mesh_max[c] <= hi[c] + thickest + DISTANCE_TOLERANCE);
        }
        test_mesh_free(&m);
        free(shrub);
    }
}

static void bush_geometry_faces_point_outwards(void **state)
{
    bush *shrub = make_bush(&(bush_desc){.seed = 77});
    mesh m = build_mesh(shrub);
    int agreeing = 0, triangles = m.g.index_count / 3;
    for (int t = 0; t < triangles; t++) {
        const uint32_t *tri = &m.indices[3 * t];
        for (int c = 0; c < 3; c++)
            assert_true(tri[c] < (uint32_t)m.g.vertex_count);
        vec3 a = vertex_position(&m.vertices[tri[0]]), b = vertex_position(&m.vertices[tri[1]]),
             c = vertex_position(&m.vertices[tri[2]]);
        vec3 face = vec3_cross(vec3_sub(b, a), vec3_sub(c, a));
        assert_true(vec3_length(face) > 0);
        vec3 normals =
            vec3_add(vec3_add(vertex_normal(&m.vertices[tri[0]]), vertex_normal(&m.vertices[tri[1]])),
                     vertex_normal(&m.vertices[tri[2]]));
        agreeing += vec3_dot(face, normals) > 0;
    }
    /* Counter-clockwise from outside, as the lit shader's normals say;
       a sharp kink may fold a sliver, so allow a few. */
    assert_true(agreeing >= triangles * 98 / 100);
    test_mesh_free(&m);
    free(shrub);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bush_branches_start_on_joints_of_earlier_branches),
        cmocka_unit_test(bush_joints_stay_within_radius_of_their_segment),
        cmocka_unit_test(bush_gravity_sags_more_towards_the_tips),
        cmocka_unit_test(bush_different_seeds_give_different_bushes),
        cmocka_unit_test(bush_same_seed_gives_the_same_bush),
        cmocka_unit_test(bush_tubes_thin_towards_tips_and_later_branches),
        cmocka_unit_test(bush_skeleton_grows_down_as_lightning),
        cmocka_unit_test(bush_geometry_is_finite_and_fits_the_skeleton),
        cmocka_unit_test(bush_geometry_faces_point_outwards),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
