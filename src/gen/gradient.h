/* gradient.h — colour gradients evaluated exactly as GIMP does (prefix gradient_).

   What it does
     A gradient maps x in [0, 1] to an RGBA colour (SPEC 3.3). It is a row
     of segments, each with a left end, a "middle" handle and a right end,
     a colour at each end, a blending function and a colouring type: the
     model of GIMP's .ggr files, which stay the source format (the build
     turns assets/gradients/NAME.ggr into gradient_NAME in gradients.h with
     tools/ggr2c). gradient_sample reproduces GIMP 2.10's
     gimp_gradient_get_color_at with RGB blending in the file's own
     (perceptual, non-linear) space, which is what GIMP's gradient editor,
     its previews and gimp-gradient-get-custom-samples show:
       - segment lookup: the first segment whose right end lies above x, so
         x exactly on a joint takes the segment to its right;
       - blending functions: linear, curved (x^(ln 0.5 / ln middle)), sine,
         sphere increasing, sphere decreasing and step, each bending the
         straight line so that the middle handle gets the half-way colour
         (step jumps there instead);
       - colouring: straight RGB, or HSV with the hue turning counter-
         clockwise (increasing) or clockwise (decreasing); equal end hues
         make a full turn, as in GIMP;
       - alpha always blends straight.

   How to use
     #include "gradients.h"                  // generated, one per asset
     float rgba[4];
     gradient_sample(&gradient_terrain_rock_snow, height, rgba);
     uint8_t texel[4];
     gradient_sample_u8(&gradient_terrain_rock_snow, height, texel);

     A gradient is plain constant data; nothing is allocated and there is
     no state. By hand:
       static const gradient_segment black_to_white[] = {
           { 1.0f, 0.0f, GRADIENT_MIDDLE_ONE / 2,
             { { 0, 0, 0, GRADIENT_COLOR_ONE },
               { GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE,
                 GRADIENT_COLOR_ONE } },
             GRADIENT_LINEAR, GRADIENT_RGB },
       };
       static const gradient grey = { black_to_white, 1 };

   Typical values
     2-6 segments per gradient, 28 bytes each. x outside [0, 1] is clamped
     (NaN reads as 0). The result lies in [0, 1] on every channel.

   Data format (why these types)
     right, right_rest   two floats whose sum is GIMP's double to about
             1e-15: a 6-decimal joint like 0.583333 is no float, and with
             only the nearest float a sample on or next to a hard edge
             would take the other side than in GIMP (or, where the handle
             sits on the joint, another colour). With the sum, x >= joint
             decides exactly as GIMP's double comparison does for every
             float x. right_rest is 0 where the joint is a float. The left
             end is the previous segment's right end (0 for the first), as
             GIMP requires anyway.
     middle  u16 fraction of the segment, GRADIENT_MIDDLE_ONE = whole: 65520
             divides by 2..10, 12, 13, 14, 15 and 16, so centred handles
             and other round fractions are exact; worst error 7.6e-6 of the
             segment width.
     rgba    u16, GRADIENT_COLOR_ONE = 1.0: 65535 = 255 * 257, so every
             8-bit colour picked in GIMP is exact; worst error 7.6e-6.
     Against GIMP itself (3925 samples of 90 gradients, see
     tools/ggr2c/testdata/README.md) the largest difference is 9.3e-5, from
     the u16 handle of a steep curved segment; 0.1/255 is the tested bound.

   Notes
     The arithmetic is IEEE-754 float and double with +, -, *, / and sqrt
     only: the curved and sine functions use series of our own, not libm's
     pow and sin, whose last bits differ between C libraries. A gradient
     therefore gives bit-identical colours on every platform and compiler
     that does not fuse multiply-adds (GCC in ISO C mode, as built here,
     does not; checked identical at -O0, -O2, -Os and -O3 -march=native).
     segment_count must be at least 1. About 25 ns a sample on the build
     machine (gimp-data mix, -O2). */
#ifndef MM_GEN_GRADIENT_H
#define MM_GEN_GRADIENT_H

#include <stdint.h>

/* The u16 value of a whole segment for gradient_segment.middle. */
#define GRADIENT_MIDDLE_ONE 65520u
/* The u16 value of colour (or alpha) 1.0. */
#define GRADIENT_COLOR_ONE 65535u

/* Blending functions; the numbers are GIMP's (GimpGradientSegmentType). */
enum gradient_blend {
    GRADIENT_LINEAR = 0,
    GRADIENT_CURVED = 1,
    GRADIENT_SINE = 2,
    GRADIENT_SPHERE_INCREASING = 3,
    GRADIENT_SPHERE_DECREASING = 4,
    GRADIENT_STEP = 5
};

/* Colouring types; the numbers are GIMP's (GimpGradientSegmentColor). */
enum gradient_coloring {
    GRADIENT_RGB = 0,
    GRADIENT_HSV_CCW = 1, /* hue increases from the left colour to the right */
    GRADIENT_HSV_CW = 2   /* hue decreases */
};

typedef struct gradient_segment {
    float right;        /* right end in [0, 1]; the left end is the previous right */
    float right_rest;   /* the exact right end minus right (see above) */
    uint16_t middle;    /* handle position inside the segment, 0..GRADIENT_MIDDLE_ONE */
    uint16_t rgba[2][4]; /* [0] left colour, [1] right colour, 0..GRADIENT_COLOR_ONE */
    uint8_t blend;      /* enum gradient_blend */
    uint8_t coloring;   /* enum gradient_coloring */
} gradient_segment;

typedef struct gradient {
    const gradient_segment *segments; /* ordered left to right, the last ends at 1 */
    uint16_t segment_count;           /* at least 1 */
} gradient;

/* The colour at x (clamped to [0, 1]) as straight (not premultiplied) RGBA
   in [0, 1]. */
void gradient_sample(const gradient *g, float x, float rgba_out[4]);

/* The same colour rounded to 8 bits per channel, as GIMP rounds its
   previews (nearest, halves up): ready for a texture. */
void gradient_sample_u8(const gradient *g, float x, uint8_t rgba_out[4]);

#endif
