/* snow.h — snowfall around the camera, a particle system (prefix snow_).

   What it does
     SPEC 3.9 / thesis 4.7.1. Every flake has a position, a velocity and a
     size. One step of dt seconds does, per flake:
         position += velocity * dt
         velocity += gravity * dt
         velocity += (air - velocity) * drag * dt  air = wind + gust + sway
     The drag is what the thesis lacked: it makes a flake settle at its own
     terminal speed (about 1 m/s, drag = g / terminal speed) and drift with
     the air instead of accelerating forever. The thesis' random velocity
     ("flakes feel the slightest breeze") is each flake's sway: a random
     velocity that wanders with a 0.8 s memory, so flakes sway and drift
     apart instead of buzzing (a kick straight into the velocity would be
     damped by the drag within 0.1 s). Each flake's terminal speed is
     tied to its size (bigger flakes fall a little faster), so the snow does
     not move as one sheet.

     The flakes live in a box that follows the camera (snow_step takes the
     box centre of this step), so a few thousand flakes fill any scene.
     A flake that leaves the box is re-emitted:
       - through the bottom: as a new flake (new size, new speed) on the
         emitter, a disc at the top of the box, at the height below the top
         that it had overshot, so the height distribution stays even;
       - through a side or the top (wind, an updraft, the box moving): at
         the opposite face, keeping its motion, as if the box repeated, so
         a camera moving fast leaves no empty or crowded face behind.
     After every step every active flake lies inside the box (closed
     bounds: centre - size/2 <= position <= centre + size/2 on every axis).

     Weather can change while the film runs: snow_set_wind changes the
     steady wind and the strength of gusts (a slowly wandering random wind
     shared by all flakes), and snow_set_active changes how many of the
     caller's flakes fall, so a blizzard can ramp up and die down without
     reallocating. Flakes switched on appear anywhere in the box's emitter
     column (not all on the top disc), so density rises at once.

   How to use
     static snow_flake flakes[SNOW_BLIZZARD_COUNT];   // caller-owned
     snow_state snow;
     snow_desc desc = {.active = SNOW_DEFAULT_COUNT, .centre = camera, .seed = 11};
     snow_init(&snow, &desc, flakes, SNOW_BLIZZARD_COUNT);
     ...
     snow_set_active(&snow, blizzard_count);       // the mishap ramps up
     snow_step(&snow, CLOCK_DT_SECONDS, camera);   // every fixed step
     // draw snow.flakes[0 .. snow.active - 1]: each starts with
     // {position.xyz, size}, a vec4 attribute at offset 0, stride
     // sizeof(snow_flake); point size = size * projection scale / depth.

     snow_reset(&snow) returns to the state snow_init made (same seed, the
     desc's wind, centre and active count), for seeking from film time 0.
     The state owns its random generator: the same desc and the same
     sequence of calls give bit-identical flakes on every platform.

   Desc fields (zero means the default)
     box_size        metres, whole box; 0: 24 x 12 x 24
     emitter_radius  metres, disc at the top centre; 0: covers the whole top
                     face. Smaller gives a local column of snow (points of
                     the disc outside the box footprint are never used).
     terminal_speed  m/s, still-air fall speed of a mid-sized flake; 0: 1
     sway_speed      m/s, typical size of a flake's own wander; 0: 0.3
     size_min/max    metres, flake diameter; 0: 0.008 / 0.025
     wind            m/s, steady wind at reset (zero is a legal calm)
     gust_speed      m/s, typical gust strength at reset (0 is calm)
     active          flakes falling at reset; 0: all of the capacity
     centre          box centre at reset, world metres
     seed            any value

   Typical values
     SNOW_DEFAULT_COUNT flakes for steady snow, up to SNOW_BLIZZARD_COUNT
     with wind (12, 0, 4) and gust_speed 4 for the blizzard. A step costs
     about 8 ns a flake (30 us for 4000). */
#ifndef MM_SCENE_SNOW_H
#define MM_SCENE_SNOW_H

#include <stdint.h>

#include "core/mathlib.h"
#include "gen/random.h"

#define SNOW_DEFAULT_COUNT 4000
#define SNOW_BLIZZARD_COUNT 16000

typedef struct snow_flake {
    vec3 position; /* world metres */
    float size;    /* metres, diameter */
    vec3 velocity; /* m/s */
    float drag;    /* 1/s, gravity / this flake's terminal speed */
    vec3 sway;     /* m/s, this flake's own random wander */
} snow_flake;

typedef struct snow_desc {
    vec3 box_size;
    float emitter_radius;
    float terminal_speed;
    float sway_speed;
    float size_min, size_max;
    vec3 wind;
    float gust_speed;
    int active;
    vec3 centre;
    uint64_t seed;
} snow_desc;

typedef struct snow_state {
    snow_desc desc;     /* defaults filled in */
    snow_flake *flakes; /* caller's array of `capacity` flakes */
    int capacity;
    int active;         /* flakes[0 .. active-1] fall and are drawn */
    vec3 centre;        /* box centre of the last step */
    vec3 wind;          /* steady wind, m/s */
    float gust_speed;   /* m/s */
    vec3 gust;          /* current gust, m/s, added to the wind */
    uint32_t reemitted; /* flakes that left the box since reset */
    rng_state rng;
} snow_state;

/* Fills in the desc's defaults, remembers the caller's flake array and
 * resets. capacity may be 0 (no snow). */
void snow_init(snow_state *s, const snow_desc *desc, snow_flake *flakes, int capacity);

/* Back to the state snow_init made. */
void snow_reset(snow_state *s);

/* One fixed step; the box is centred on box_centre for this step. */
void snow_step(snow_state *s, float dt, vec3 box_centre);

/* Steady wind (m/s) and gust strength (m/s) from now on. */
void snow_set_wind(snow_state *s, vec3 wind, float gust_speed);

/* How many flakes fall, clamped to 0..capacity. Newly active flakes are
 * emitted at once anywhere in the emitter's column of the box. */
void snow_set_active(snow_state *s, int active);

#endif
