/* A cloth flag as a cellular automaton of masses and springs: see flag.h
 * for the manual and for why it is stable. */
#include "scene/flag.h"

#include "gen/random.h"

/* ---------------------------------------------------------------- constants */

#define FLAG_GRAVITY 9.81f      /* m/s^2 */
#define FLAG_DEFAULT_WIDTH 1.5f /* m, pole to free edge */
/* After its XPBD pass a step makes strain limiter passes, repeated while a
 * pass still had to move a spring by more than this fraction of its rest
 * length, up to the maximum (on average the shipped calm needs 1.6 passes
 * a step, windy 2.2, the storm 3.4; only weather far beyond them nears
 * the cap). */
#define FLAG_LIMIT_TOLERANCE 0.1f
#define FLAG_LIMIT_MAX_PASSES 16
/* The gust signal: two octaves of smooth value noise. */
#define FLAG_GUST_OCTAVE_RATIO 2.7    /* the second octave's frequency, relative */
#define FLAG_GUST_OCTAVE_WEIGHT 0.35f /* its share of the signal */
#define FLAG_GUST_OCTAVE_OFFSET 17.3  /* decorrelates it from the first */
/* A gust front travels down the flag at the wind's speed, at least this. */
#define FLAG_MIN_GUST_TRAVEL 1.0f /* m/s */
/* Noise streams of the gust along the wind and of the sideways swirl. */
#define FLAG_STREAM_ALONG 0x68e31da4u
#define FLAG_STREAM_SIDEWAYS 0xb5297a4du
#define FLAG_STREAM_OCTAVE 0x1b56c4e9u
#define FLAG_LATTICE_PRIME 0x9e3779b1u

/* The shipped weather; flag_test flies each for ten gusting minutes. */
static const flag_params flag_presets[FLAG_PRESET_COUNT] = {
    [FLAG_PRESET_WINDY] = {.mass = 0.2f,
                           .elasticity = 0.01f,
                           .damping = 0.1f,
                           .wind_drag = 3.5f,
                           .wind = {8.0f, 0, 1.0f},
                           .gust = 0.4f,
                           .gust_frequency = 0.5f},
    [FLAG_PRESET_CALM] = {.mass = 0.2f,
                          .elasticity = 0.02f,
                          .damping = 0.2f,
                          .wind_drag = 3.5f,
                          .wind = {3.5f, 0, 0.8f},
                          .gust = 0.5f,
                          .gust_frequency = 0.3f},
    [FLAG_PRESET_STORM] = {.mass = 0.2f,
                           .elasticity = 0.01f,
                           .damping = 0.1f,
                           .wind_drag = 3.5f,
                           .wind = {15.0f, 0, 2.0f},
                           .gust = 0.6f,
                           .gust_frequency = 1.0f},
};

/* ---------------------------------------------------------------- helpers */

static int flag_clamp(int value, int low, int high)
{
    return value < low ? low : value > high ? high : value;
}

static float flag_hash_unit(uint32_t n)
{
    /* A 32-bit integer mix (two multiply-xorshift rounds), to [-1, 1). */
    n ^= n >> 16;
    n *= 0x7feb352du;
    n ^= n >> 15;
    n *= 0x846ca68bu;
    n ^= n >> 16;
    return (float)(n >> 8) * (2.0f / 16777216.0f) - 1.0f;
}

/* Smooth 1-D value noise in [-1, 1]: random values at whole numbers,
 * joined by smoothstep. */
static float flag_value_noise(double s, uint32_t stream)
{
    double lattice = floor(s);
    float t = (float)(s - lattice);
    uint32_t i = (uint32_t)(int64_t)lattice;
    float a = flag_hash_unit(i * FLAG_LATTICE_PRIME ^ stream);
    float b = flag_hash_unit((i + 1) * FLAG_LATTICE_PRIME ^ stream);
    return a + (b - a) * (t * t * (3 - 2 * t));
}

static float flag_gust_noise(double s, uint32_t stream)
{
    return (1 - FLAG_GUST_OCTAVE_WEIGHT) * flag_value_noise(s, stream) +
           FLAG_GUST_OCTAVE_WEIGHT * flag_value_noise(s * FLAG_GUST_OCTAVE_RATIO + FLAG_GUST_OCTAVE_OFFSET,
                                                      stream ^ FLAG_STREAM_OCTAVE);
}

/* A cell's normal from its neighbours (one-sided at the edges), not yet
 * of unit length: along the row towards the free edge, crossed with up
 * the column. */
static vec3 flag_cross_normal(const flag_state *f, int column, int row)
{
    int left = flag_clamp(column - 1, 0, f->columns - 1), right = flag_clamp(column + 1, 0, f->columns - 1);
    int up = flag_clamp(row - 1, 0, f->rows - 1), down = flag_clamp(row + 1, 0, f->rows - 1);
    vec3 across = vec3_sub(f->position[flag_cell(f, right, row)], f->position[flag_cell(f, left, row)]);
    vec3 upwards = vec3_sub(f->position[flag_cell(f, column, up)], f->position[flag_cell(f, column, down)]);
    return vec3_cross(across, upwards);
}

/* The air at every cell for the current time: the gusting wind of each
 * column, scaled by the cell's own variation. */
static void flag_update_air(flag_state *f)
{
    const flag_params *p = &f->params;
    float speed = vec3_length(p->wind);
    vec3 sideways = vec3_make(-p->wind.z, 0, p->wind.x);
    sideways = vec3_length(sideways) > 0 ? vec3_normalize(sideways) : vec3_make(0, 0, 1);
    float travel = speed > FLAG_MIN_GUST_TRAVEL ? speed : FLAG_MIN_GUST_TRAVEL;
    for (int column = 0; column < f->columns; column++) {
        double distance = (double)column * f->rest_across;
        double phase = (f->time_seconds - distance / travel) * p->gust_frequency;
        float along = 1 + p->gust * flag_gust_noise(phase, FLAG_STREAM_ALONG);
        float swirl = speed * p->gust * FLAG_GUST_SWIRL * flag_gust_noise(phase, FLAG_STREAM_SIDEWAYS);
        vec3 air = vec3_add(vec3_scale(p->wind, along), vec3_scale(sideways, swirl));
        for (int row = 0; row < f->rows; row++) {
            int cell = flag_cell(f, column, row);
            f->air[cell] = vec3_scale(air, f->wind_variation[cell]);
        }
    }
}

/* One spring between cells a and b, projected (see flag.h): both ends move
 * along it in proportion to their inverse masses (an anchored cell has
 * none). As XPBD (limit false) it removes the share of the length error
 * that the compliance alpha leaves; as the strain limiter (limit true) it
 * acts only outside the band, and then fully, to the band's edge, and
 * raises *worst to the excess it met (a fraction of the rest length). */
static void flag_spring(flag_state *f, int a, int b, float rest, float alpha, bool limit, float *worst)
{
    float weight_a = f->anchored[a] ? 0.0f : 1.0f, weight_b = f->anchored[b] ? 0.0f : 1.0f;
    if (weight_a + weight_b == 0)
        return;
    vec3 d = vec3_sub(f->position[b], f->position[a]);
    float length_squared = vec3_dot(d, d);
    float target = rest, softness = alpha;
    if (limit) {
        float longest = rest * (1 + FLAG_STRETCH_LIMIT), shortest = rest * (1 - FLAG_COMPRESS_LIMIT);
        /* Most springs are in the band: squares spare their roots. */
        bool too_long = length_squared > longest * longest;
        if (!too_long && length_squared >= shortest * shortest)
            return;
        target = too_long ? longest : shortest;
        softness = 0;
    }
    float length = sqrtf(length_squared);
    if (!(length > 0))
        return;
    float excess = length - target;
    if (limit && fabsf(excess) > *worst * rest)
        *worst = fabsf(excess) / rest;
    float correction = excess / (length * (weight_a + weight_b + softness));
    /* Anchored cells are never written, not even with a zero. */
    if (weight_a > 0)
        f->position[a] = vec3_add(f->position[a], vec3_scale(d, weight_a * correction));
    if (weight_b > 0)
        f->position[b] = vec3_sub(f->position[b], vec3_scale(d, weight_b * correction));
}

/* One Gauss-Seidel pass over every spring, column by column from the pole
 * out, so that the anchors' hold travels to the free edge in one pass.
 * Within a column the springs go in groups that share no cell (the
 * vertical ones in two alternate halves, then those to the next column,
 * one direction at a time), so that the processor overlaps their square
 * roots and divisions instead of waiting for each in turn. Returns the
 * limiter's worst excess (0 for XPBD). */
static float flag_sweep(flag_state *f, float alpha, bool limit)
{
    int rows = f->rows;
    /* Per group: first row, row step, rows short of the column's end,
     * which neighbour (cell index offset) and which rest length. */
    const struct {
        int first_row, row_step, rows_short, neighbour;
        float rest;
    } groups[] = {
        {0, 2, 1, 1, f->rest_down},
        {1, 2, 1, 1, f->rest_down},
        {0, 1, 0, rows, f->rest_across},
        {0, 1, 1, rows + 1, f->rest_diagonal},
        {1, 1, 0, rows - 1, f->rest_diagonal},
    };
    float worst = 0;
    for (int column = 0; column < f->columns; column++) {
        /* The last column has only its vertical springs. */
        int group_count = column + 1 < f->columns ? 5 : 2;
        for (int group = 0; group < group_count; group++)
            for (int row = groups[group].first_row; row < rows - groups[group].rows_short;
                 row += groups[group].row_step) {
                int a = column * rows + row;
                flag_spring(f, a, a + groups[group].neighbour, groups[group].rest, alpha, limit, &worst);
            }
    }
    return worst;
}

/* Long-range attachments (Kim, Chentanez and Mueller, "Long Range
 * Attachments - A Method to Simulate Inextensible Clothing", 2012): no
 * cell may be farther from an anchor than across the flat cloth, so the
 * weight of the whole flag cannot stretch it. Each cell is tied to the
 * anchors (column 0) at the top of the pole, in its own row and at the
 * bottom; a tie only pulls (a cell may come closer: the cloth folds). */
static void flag_apply_tethers(flag_state *f)
{
    for (int column = 1; column < f->columns; column++)
        for (int row = 0; row < f->rows; row++) {
            int cell = flag_cell(f, column, row), anchor_rows[FLAG_TIES] = {0, row, f->rows - 1};
            if (f->anchored[cell])
                continue;
            for (int tie = 0; tie < FLAG_TIES; tie++) {
                int anchor = flag_cell(f, 0, anchor_rows[tie]);
                float reach_squared = f->tie_reach_squared[cell][tie];
                vec3 d = vec3_sub(f->position[cell], f->position[anchor]);
                float distance_squared = vec3_dot(d, d);
                if (f->anchored[anchor] && distance_squared > reach_squared)
                    f->position[cell] =
                        vec3_add(f->position[anchor], vec3_scale(d, sqrtf(reach_squared / distance_squared)));
            }
        }
}

/* ---------------------------------------------------------------- public */

flag_params flag_preset_params(flag_preset preset)
{
    return flag_presets[preset >= 0 && preset < FLAG_PRESET_COUNT ? preset : FLAG_PRESET_WINDY];
}

void flag_init(flag_state *f, const flag_desc *desc)
{
    flag_desc d = *desc;
    d.columns = flag_clamp(d.columns > 0 ? d.columns : FLAG_DEFAULT_COLUMNS, 2, FLAG_MAX_COLUMNS);
    d.rows = flag_clamp(d.rows > 0 ? d.rows : FLAG_DEFAULT_ROWS, 2, FLAG_MAX_ROWS);
    if (d.width <= 0)
        d.width = FLAG_DEFAULT_WIDTH;
    if (d.height <= 0)
        d.height = d.width * (float)(d.rows - 1) / (float)(d.columns - 1);
    f->desc = d;
    f->columns = d.columns;
    f->rows = d.rows;
    f->rest_across = d.width / (float)(d.columns - 1);
    f->rest_down = d.height / (float)(d.rows - 1);
    f->rest_diagonal = sqrtf(f->rest_across * f->rest_across + f->rest_down * f->rest_down);
    flag_reset(f);
}

void flag_reset(flag_state *f)
{
    rng_state rng;
    rng_seed(&rng, f->desc.seed);
    for (int column = 0; column < f->columns; column++)
        for (int row = 0; row < f->rows; row++) {
            int cell = flag_cell(f, column, row), anchor_rows[FLAG_TIES] = {0, row, f->rows - 1};
            /* (float)-row, not -(float)row: the top row must be +0, not -0. */
            f->position[cell] = vec3_make((float)column * f->rest_across, (float)-row * f->rest_down, 0);
            f->velocity[cell] = vec3_make(0, 0, 0);
            f->anchored[cell] = column == 0;
            f->wind_variation[cell] = rng_float(&rng, 1 - FLAG_CELL_VARIATION, 1 + FLAG_CELL_VARIATION);
            for (int tie = 0; tie < FLAG_TIES; tie++) {
                float across = (float)column * f->rest_across;
                float down = (float)(row - anchor_rows[tie]) * f->rest_down;
                f->tie_reach_squared[cell][tie] = across * across + down * down;
            }
        }
    f->time_seconds = 0;
    flag_params params = flag_preset_params(f->desc.preset);
    flag_set_params(f, &params);
}

void flag_set_params(flag_state *f, const flag_params *params)
{
    f->params = *params;
    /* A massless cloth would divide by zero; an elasticity of zero or
     * less means rigid springs, which the projection handles exactly. */
    if (!(f->params.mass > 0))
        f->params.mass = flag_presets[FLAG_PRESET_WINDY].mass;
    if (!(f->params.elasticity > 0))
        f->params.elasticity = 0;
    f->cell_mass = f->params.mass / (float)(f->columns * f->rows);
}

void flag_step(flag_state *f, float dt)
{
    if (!(dt > 0))
        return;
    const flag_params *p = &f->params;
    int cells = f->columns * f->rows;
    flag_update_air(f);
    for (int column = 0; column < f->columns; column++)
        for (int row = 0; row < f->rows; row++)
            f->normal[flag_cell(f, column, row)] = flag_cross_normal(f, column, row);
    /* The forces that are not springs change the velocities (the drag is
     * capped at 1: the air can bring a cell to its own speed, never past
     * it), then the cells move. */
    float drag = p->wind_drag * dt < 1 ? p->wind_drag * dt : 1;
    float keep = 1 - p->damping * dt > 0 ? 1 - p->damping * dt : 0;
    float fall = keep * FLAG_GRAVITY * dt;
    for (int cell = 0; cell < cells; cell++) {
        if (f->anchored[cell])
            continue;
        /* The air pushes mostly across the cloth, a little along it (the
         * normal is not of unit length: divide by its square instead). */
        vec3 relative_air = vec3_sub(f->air[cell], f->velocity[cell]);
        vec3 n = f->normal[cell];
        float n_squared = vec3_dot(n, n);
        vec3 across =
            n_squared > 0 ? vec3_scale(n, vec3_dot(relative_air, n) / n_squared) : vec3_make(0, 0, 0);
        vec3 along = vec3_sub(relative_air, across);
        vec3 push = vec3_add(across, vec3_scale(along, FLAG_SKIN_FRICTION));
        /* The velocity is kept without gravity's share, for step 5. */
        f->velocity[cell] = vec3_scale(vec3_add(f->velocity[cell], vec3_scale(push, drag)), keep);
        vec3 v = f->velocity[cell];
        v.y -= fall;
        f->previous[cell] = f->position[cell];
        f->position[cell] = vec3_add(f->position[cell], vec3_scale(v, dt));
    }
    /* The springs, with the compliance in units of a free cell's inverse
     * mass (XPBD's alpha / dt^2); the ties; the limiter last, since the
     * ties move cells after the springs. */
    flag_sweep(f, p->elasticity * f->cell_mass / (dt * dt), false);
    flag_apply_tethers(f);
    for (int pass = 0; pass < FLAG_LIMIT_MAX_PASSES; pass++)
        if (flag_sweep(f, 0, true) < FLAG_LIMIT_TOLERANCE)
            break;
    /* The velocity is what the position did, corrections included, but
     * no faster than the air and inertia made it plus what gravity adds
     * along the way the cell actually went (downwards): the constraints
     * do no work, as for a bead on a wire, so the passes cannot feed
     * their leftovers back as motion. */
    for (int cell = 0; cell < cells; cell++)
        if (!f->anchored[cell]) {
            vec3 v = vec3_scale(vec3_sub(f->position[cell], f->previous[cell]), 1.0f / dt);
            float speed = vec3_length(v);
            float allowed = vec3_length(f->velocity[cell]) + (v.y < 0 && speed > 0 ? fall * -v.y / speed : 0);
            f->velocity[cell] = speed > allowed ? vec3_scale(v, allowed / speed) : v;
        }
    f->time_seconds += dt;
}

void flag_build_geometry(const flag_state *f, geometry *g)
{
    static const float white[4] = {1, 1, 1, 1};
    uint32_t first = (uint32_t)g->vertex_count;
    for (int column = 0; column < f->columns; column++)
        for (int row = 0; row < f->rows; row++)
            geometry_vertex_uv(
                g, f->position[flag_cell(f, column, row)], vec3_normalize(flag_cross_normal(f, column, row)),
                white, (float)column / (float)(f->columns - 1), 1 - (float)row / (float)(f->rows - 1));
    for (int column = 0; column + 1 < f->columns; column++)
        for (int row = 0; row + 1 < f->rows; row++) {
            uint32_t top_left = first + (uint32_t)flag_cell(f, column, row);
            uint32_t bottom_left = top_left + 1;
            uint32_t top_right = top_left + (uint32_t)f->rows;
            uint32_t bottom_right = top_right + 1;
            geometry_triangle(g, bottom_left, bottom_right, top_right);
            geometry_triangle(g, bottom_left, top_right, top_left);
        }
}

void flag_update_vertices(const flag_state *f, gfx_vertex *vertices)
{
    for (int column = 0; column < f->columns; column++)
        for (int row = 0; row < f->rows; row++) {
            int cell = flag_cell(f, column, row);
            vec3 p = f->position[cell], n = vec3_normalize(flag_cross_normal(f, column, row));
            gfx_vertex *v = &vertices[cell];
            v->position[0] = p.x;
            v->position[1] = p.y;
            v->position[2] = p.z;
            v->normal[0] = n.x;
            v->normal[1] = n.y;
            v->normal[2] = n.z;
        }
}
