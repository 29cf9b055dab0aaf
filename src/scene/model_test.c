#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "scene/model.h"

/* A camera at the origin looking down -z, 90 degrees tall, square, seeing
 * from 0.1 m to 100 m. */
static mat4 camera(void)
{
    return mat4_mul(mat4_perspective(MM_PI * 0.5f, 1, 0.1f, 100),
                    mat4_look_at(vec3_make(0, 0, 0), vec3_make(0, 0, -1), vec3_make(0, 1, 0)));
}

static model_bounds box_at(vec3 centre, float half)
{
    return (model_bounds){vec3_make(centre.x - half, centre.y - half, centre.z - half),
                          vec3_make(centre.x + half, centre.y + half, centre.z + half)};
}

static void a_box_in_front_of_the_camera_is_visible(void **state)
{
    mat4 vp = camera();
    assert_true(model_bounds_visible(box_at(vec3_make(0, 0, -10), 1), &vp));
    /* Near the edge of the view, inside it. */
    assert_true(model_bounds_visible(box_at(vec3_make(8, 0, -10), 0.5f), &vp));
}

static void a_box_behind_beside_or_beyond_the_view_is_culled(void **state)
{
    mat4 vp = camera();
    assert_false(model_bounds_visible(box_at(vec3_make(0, 0, 10), 1), &vp));      /* behind */
    assert_false(model_bounds_visible(box_at(vec3_make(30, 0, -10), 1), &vp));    /* right */
    assert_false(model_bounds_visible(box_at(vec3_make(-30, 0, -10), 1), &vp));   /* left */
    assert_false(model_bounds_visible(box_at(vec3_make(0, 30, -10), 1), &vp));    /* above */
    assert_false(model_bounds_visible(box_at(vec3_make(0, -30, -10), 1), &vp));   /* below */
    assert_false(model_bounds_visible(box_at(vec3_make(0, 0, -200), 1), &vp));    /* past the far plane */
}

/* Conservative: a box the camera stands in, or one that straddles an edge
 * of the view, is drawn. */
static void a_box_around_the_camera_or_across_an_edge_is_visible(void **state)
{
    mat4 vp = camera();
    assert_true(model_bounds_visible(box_at(vec3_make(0, 0, 0), 5), &vp));
    assert_true(model_bounds_visible(box_at(vec3_make(10, 0, -10), 1.5f), &vp));
    /* A huge box whose corners are all outside but which fills the view. */
    assert_true(model_bounds_visible(box_at(vec3_make(0, 0, -50), 1000), &vp));
}

/* Placement moves the box: the world bounds follow the model. */
static void a_moved_model_is_culled_where_it_now_is(void **state)
{
    static const model_class still = {"still", 0, 0, 0, 0};
    model m = model_make(&still, box_at(vec3_make(0, 0, 0), 1));
    mat4 vp = camera();
    model_place(&m, vec3_make(0, 0, -10));
    assert_true(model_bounds_visible(model_world_bounds(&m), &vp));
    model_place(&m, vec3_make(0, 0, 10));
    assert_false(model_bounds_visible(model_world_bounds(&m), &vp));
}

static int drawn;
static void count_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    drawn++;
}

static void models_draw_skips_what_is_off_or_out_of_view(void **state)
{
    static const model_class counted = {"counted", 0, 0, count_draw, 0};
    model models[3] = {model_make(&counted, box_at(vec3_make(0, 0, 0), 1)),
                       model_make(&counted, box_at(vec3_make(0, 0, 0), 1)),
                       model_make(&counted, box_at(vec3_make(0, 0, 0), 1))};
    model_place(&models[0], vec3_make(0, 0, -10));   /* in view */
    model_place(&models[1], vec3_make(0, 0, 10));    /* behind */
    model_place(&models[2], vec3_make(0, 0, -10));   /* in view, but off */
    models[2].draw_enabled = false;
    scene_view view = {.view_projection = camera()};
    drawn = 0;
    assert_int_equal(models_draw(models, 3, &view, 0), 1);
    assert_int_equal(drawn, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_box_in_front_of_the_camera_is_visible),
        cmocka_unit_test(a_box_behind_beside_or_beyond_the_view_is_culled),
        cmocka_unit_test(a_box_around_the_camera_or_across_an_edge_is_visible),
        cmocka_unit_test(a_moved_model_is_culled_where_it_now_is),
        cmocka_unit_test(models_draw_skips_what_is_off_or_out_of_view),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
