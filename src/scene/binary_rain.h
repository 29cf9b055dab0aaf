/* binary_rain.h — the fall through uninitialised memory: ones and zeros
   raining in a closed box (prefix binary_rain_).

   What it does
     SPEC 3.9 / thesis 4.7.2, story beat 7. Every particle is a glyph, the
     digit 1 or 0, with a position, a fall speed and a rotation about the
     vertical axis (each spins at its own steady rate). The motion is the
     snow's without the random term, so glyphs fall along vertical lines:
         y -= speed * dt
         speed += (gravity - drag * speed) * dt     drag = g / terminal speed
     Glyphs start at their terminal speed (the fall is already under way
     when the beat begins), so they look steady; each has its own terminal
     speed, so they overtake one another.

     The box cannot be left: a glyph that falls out of the bottom comes back
     at the top, and one carried out of the top comes back at the bottom,
     by the distance it overshot; x and z never change, not even then. The
     renderer wraps the box in a black shell, which hides the wrap.

     The narrator falls through this. Rather than move the camera out of
     the box, the box falls with the camera: binary_rain_set_stream(r, s)
     says the box (and camera) falls at s m/s, so each glyph moves at
     (s - its speed) relative to the box and streams past upwards when the
     camera falls faster than the glyphs. Positions are box space: the box
     is centred on the origin (the lead places the model).

   How to use
     static binary_rain_glyph glyphs[BINARY_RAIN_DEFAULT_COUNT];
     binary_rain_state rain;
     binary_rain_desc desc = {.seed = 7};
     binary_rain_init(&rain, &desc, glyphs, BINARY_RAIN_DEFAULT_COUNT);
     binary_rain_set_stream(&rain, 12);          // the narrator falls
     binary_rain_step(&rain, CLOCK_DT_SECONDS);  // every fixed step
     // draw each glyph: its digit's quad at position, rotated by angle
     // about y (box space).

     binary_rain_reset returns to the state binary_rain_init made. No
     randomness after init: stepping is plain arithmetic, bit-identical
     on every platform.

   Desc fields (zero means the default)
     box_size         metres, whole box; 0: 16 x 32 x 16
     speed_min/max    m/s, terminal fall speeds; 0: 2 / 6
     spin_min/max     rad/s, spin rates (either sense at random); 0: 0.5 / 3
     stream_speed     m/s, the box's own fall at reset (0: glyphs fall past
                      a still camera)
     seed             any value

   Typical values
     BINARY_RAIN_DEFAULT_COUNT glyphs of about 0.6 m for the default box;
     stream speeds from 0 (hovering in the memory) to 20 (a plunge). A
     step costs about 2 ns a glyph. */
#ifndef MM_SCENE_BINARY_RAIN_H
#define MM_SCENE_BINARY_RAIN_H

#include <stdint.h>

#include "core/mathlib.h"

#define BINARY_RAIN_DEFAULT_COUNT 600

typedef struct binary_rain_glyph {
    vec3 position;  /* box space metres */
    float angle;    /* radians about y, in [0, 2 pi) */
    float speed;    /* m/s, downwards */
    float terminal; /* m/s, the speed it settles at */
    float spin;     /* rad/s about y, either sign */
    int digit;      /* 0 or 1 */
} binary_rain_glyph;

typedef struct binary_rain_desc {
    vec3 box_size;
    float speed_min, speed_max;
    float spin_min, spin_max;
    float stream_speed;
    uint64_t seed;
} binary_rain_desc;

typedef struct binary_rain_state {
    binary_rain_desc desc;     /* defaults filled in */
    binary_rain_glyph *glyphs; /* caller's array of `count` glyphs */
    int count;
    float stream_speed; /* m/s, the box falls this fast */
    uint32_t wraps;     /* glyphs that came back round since reset */
} binary_rain_state;

void binary_rain_init(binary_rain_state *r, const binary_rain_desc *desc, binary_rain_glyph *glyphs,
                      int count);

/* Back to the state binary_rain_init made. */
void binary_rain_reset(binary_rain_state *r);

void binary_rain_step(binary_rain_state *r, float dt);

/* The box (and the camera in it) falls at speed m/s from now on;
 * negative rises. */
void binary_rain_set_stream(binary_rain_state *r, float speed);

#endif
