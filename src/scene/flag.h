/* flag.h — a cloth flag blowing from its pole, a cellular automaton of
   masses and springs (prefix flag_).

   What it does
     SPEC 3.10 / thesis 4.8.1. The flag is a grid of cells, each with a
     position, a velocity and an "anchored" mark; the column along the pole
     is anchored and never moves. The flag has a mass (spread evenly over
     its cells) and an elasticity. Every cell is pulled towards the rest
     distance of its 8 neighbours (structural springs along rows and
     columns, shear springs along the diagonals) by a force equal to the
     distance error divided by the elasticity: elasticity is in metres per
     newton, the higher the saggier. a = F / m, v += a dt, minus losses;
     gravity and a gusting wind act on every cell. One flag_step per fixed
     10 ms step, about 20 to 35 us for the default 24 x 16 cells.

   Why it stays stable (the thesis' flag oscillated and tore)
     Explicit springs stiff enough to look like cloth need k dt^2 / m far
     above 4 at 10 ms, where explicit (and symplectic) Euler overshoots
     the rest length by more each step and explodes; enough substeps to
     avoid that cost ~20 passes a step. Instead each step is:
     1. Velocities take gravity, the air and the losses; cells move.
     2. XPBD (Macklin, Mueller and Chentanez, "XPBD: Position-Based
        Simulation of Compliant Constrained Dynamics", 2016): one pass
        over the springs moves both ends of each along it by
        error / (w_a + w_b + elasticity m / dt^2) in units of the cells'
        inverse masses w. That is the thesis' spring, force = error /
        elasticity, solved implicitly: a soft spring moves its ends by
        exactly the explicit F / m dt^2, a stiff one at most to its rest
        length and never past it, so no stiffness and no dt can make it
        overshoot and grow. The pass goes from the pole outwards, so the
        anchors' hold reaches the free edge at once.
     3. Long-range ties (Kim, Chentanez and Mueller, 2012): no cell may be
        farther from the anchors at the top, in its row and at the bottom
        of the pole than across the flat cloth, so the weight of the whole
        flag cannot creep it longer.
     4. A strain limiter (Provot, "Deformation constraints in a mass-spring
        model to describe rigid cloth behavior", 1995): any spring shorter
        than 1 - FLAG_COMPRESS_LIMIT or longer than 1 + FLAG_STRETCH_LIMIT
        times its rest length is moved back to that edge; passes repeat
        while one still had to move a spring by more than a tenth of its
        length (at most 16). The cloth cannot tear.
     5. Velocities become what the positions did, v = (x - x_before) / dt,
        but no faster than the air and inertia made them plus what gravity
        adds along the way the cell actually went (g dt times how much of
        the motion is downwards): constraints do no work, as for a bead on
        a wire. Corrections may redirect a cell or slow it (an inelastic
        collision along a spring), never speed it up, so Gauss-Seidel
        passes that do not fully converge cannot feed their leftovers back
        as motion (which made a flag creep round its pole in still air).
        The drag is capped so that the air can bring a cell to its own
        speed but never past it.
     What it guarantees (flag_test): at every shipped preset, for ten
     minutes of gusting wind at the fixed step, every spring stays within
     0.7..1.25 of its rest length (the limiter's 0.8..1.1 plus what its
     last pass may leave), the kinetic energy stays below the bound
     below and does not grow, anchored cells are bit-identical; in weather
     far beyond them (rubbery, rigid, undamped, a hurricane, a feather-
     light cloth in a 5 Hz gale) the state stays finite and every spring
     within 0.5..1.5.

   Wind
     Each cell feels the air moving relative to it: mostly the part across
     the cloth (a sail), a little along it (skin friction). The air is the
     steady wind times a gust factor, a smooth deterministic noise of time
     that travels down the flag at the wind's speed (the free edge feels a
     gust later than the pole), plus a sideways swirl of the same kind,
     times a fixed per-cell variation drawn from the seed. Only +, *, /,
     sqrtf and floor are involved, all exact in IEEE arithmetic, so a run
     is bit-identical on every platform.

   Energy bound
     Only the air and gravity add speed, the passes never do (5): with
     drag = wind_drag dt (at most 1), keep = 1 - damping dt and A the
     fastest air, |wind| (1 + gust) (1 + FLAG_CELL_VARIATION) sqrt(1 +
     FLAG_GUST_SWIRL^2), a step takes a speed v to at most keep ((1 - drag
     FLAG_SKIN_FRICTION) v + drag A + g dt). So no cell ever moves faster
     than the fixed point V = keep (drag A + g dt) / (1 - keep (1 - drag
     FLAG_SKIN_FRICTION)), and the kinetic energy never exceeds 1/2 mass
     V^2: a proof that the flag cannot blow up, at any parameters with
     some drag or damping (loose: the presets fly far below it).

   How to use
     static flag_state flag;                    // 60 KB of fixed arrays, no allocation
     flag_init(&flag, &(flag_desc){.preset = FLAG_PRESET_WINDY, .seed = 3});
     flag_step(&flag, CLOCK_DT_SECONDS);        // every fixed step

     static gfx_vertex vertices[FLAG_MAX_CELLS];
     static uint32_t indices[FLAG_MAX_INDICES];
     geometry g = geometry_make(vertices, FLAG_MAX_CELLS, indices, FLAG_MAX_INDICES);
     flag_build_geometry(&flag, &g);            // once: vertices, uv, triangles
     flag_update_vertices(&flag, vertices);     // every frame: positions, normals

     Cell (column, row) is index flag_cell(f, column, row) of the arrays,
     and the same index in the vertices; column 0 is the pole, row 0 the
     top. Model space: the top of the pole edge is the origin, the cloth
     hangs in -y and reaches out along +x at rest, its front (counter-
     clockwise) face towards +z. uv runs 0..1 over the cloth, u from the
     pole, v up from the bottom edge (OpenGL's convention); the colour is
     white, for the texture to give. The cloth is thin: draw both faces.
     flag_set_params changes the weather while the film runs; flag_reset
     returns to the init state with the desc's preset.

   Desc fields (zero means the default)
     columns, rows  cells; 0: FLAG_DEFAULT_COLUMNS x FLAG_DEFAULT_ROWS;
                    clamped to 2..FLAG_MAX_*
     width          metres from the pole to the free edge; 0: 1.5
     height         metres along the pole; 0: square cells (0.98 m)
     preset         the weather at reset (FLAG_PRESET_WINDY is 0)
     seed           the per-cell wind variation

   Typical values (flag_params; the presets are in flag.c)
     mass 0.2 kg for 1.5 x 1 m of nylon; elasticity 0.01..0.02 m/N (firm
     cloth; 0 is rigid springs, 0.5 visibly rubbery); damping 0.1..0.2 /s;
     wind_drag 3.5 /s; wind 3.5 m/s (calm), 8 (windy), 15 (storm) along
     +x, gust 0.4..0.6 of it, 0.3..1 Hz. */
#ifndef MM_SCENE_FLAG_H
#define MM_SCENE_FLAG_H

#include <stdbool.h>
#include <stdint.h>

#include "core/mathlib.h"
#include "gfx/geometry.h"

#define FLAG_DEFAULT_COLUMNS 24
#define FLAG_DEFAULT_ROWS 16
#define FLAG_MAX_COLUMNS 32
#define FLAG_MAX_ROWS 24
#define FLAG_MAX_CELLS (FLAG_MAX_COLUMNS * FLAG_MAX_ROWS)
#define FLAG_MAX_INDICES ((FLAG_MAX_COLUMNS - 1) * (FLAG_MAX_ROWS - 1) * 6)

/* The strain limiter's band, relative to a spring's rest length. */
#define FLAG_STRETCH_LIMIT 0.1f
#define FLAG_COMPRESS_LIMIT 0.2f
/* Per-cell wind strength varies by up to this fraction either way. */
#define FLAG_CELL_VARIATION 0.15f
/* The sideways swirl's strength relative to the gust along the wind. */
#define FLAG_GUST_SWIRL 0.35f
/* Air along the cloth drags it this much less than air across it. */
#define FLAG_SKIN_FRICTION 0.15f
/* Long-range ties per cell: to the anchors at the top, in its row and at
 * the bottom of the pole. */
#define FLAG_TIES 3

typedef enum flag_preset {
    FLAG_PRESET_WINDY, /* the default: a steady breeze, the flag stands out */
    FLAG_PRESET_CALM,  /* light air: the flag droops and stirs */
    FLAG_PRESET_STORM, /* the blizzard: it streams and flutters hard */
    FLAG_PRESET_COUNT
} flag_preset;

typedef struct flag_params {
    float mass;           /* kg, whole cloth */
    float elasticity;     /* m/N: stretch of one spring per newton */
    float damping;        /* 1/s: loss of every cell's own velocity */
    float wind_drag;      /* 1/s: how fast air across the cloth drags it along */
    vec3 wind;            /* m/s, model space */
    float gust;           /* gust strength relative to the wind, 0..1 */
    float gust_frequency; /* Hz, how often gusts come */
} flag_params;

typedef struct flag_desc {
    int columns, rows;
    float width, height;
    flag_preset preset;
    uint64_t seed;
} flag_desc;

typedef struct flag_state {
    flag_desc desc; /* defaults filled in */
    flag_params params;
    int columns, rows;
    float cell_mass;               /* kg */
    float rest_across;             /* m, spring rest lengths: along a row, */
    float rest_down;               /* along a column */
    float rest_diagonal;           /* and across a cell */
    double time_seconds;           /* since reset; drives the gusts */
    vec3 position[FLAG_MAX_CELLS]; /* model space metres, at flag_cell */
    vec3 velocity[FLAG_MAX_CELLS]; /* m/s */
    bool anchored[FLAG_MAX_CELLS];
    float wind_variation[FLAG_MAX_CELLS];
    float tie_reach_squared[FLAG_MAX_CELLS][FLAG_TIES]; /* m^2 */
    /* Scratch for one step, here so that stepping never allocates. */
    vec3 previous[FLAG_MAX_CELLS];
    vec3 normal[FLAG_MAX_CELLS];
    vec3 air[FLAG_MAX_CELLS];
} flag_state;

/* The index of cell (column, row): cells are stored column by column. */
static inline int flag_cell(const flag_state *f, int column, int row)
{
    return column * f->rows + row;
}

/* The shipped parameter sets, each stable at the fixed step. */
flag_params flag_preset_params(flag_preset preset);

void flag_init(flag_state *f, const flag_desc *desc);

/* Back to the state flag_init made: flat, still, the desc's preset. */
void flag_reset(flag_state *f);

/* New weather or cloth from the next step on. */
void flag_set_params(flag_state *f, const flag_params *params);

void flag_step(flag_state *f, float dt);

/* The cloth as columns x rows vertices in cell order (white, uv over the
 * cloth, smooth normals) and 2 (columns-1) (rows-1) counter-clockwise
 * triangles; a dry run with capacity 0 counts them. */
void flag_build_geometry(const flag_state *f, geometry *g);

/* Rewrites the positions and smooth normals of the vertices that
 * flag_build_geometry wrote, in the same order. */
void flag_update_vertices(const flag_state *f, gfx_vertex *vertices);

#endif
