/* GIMP-exact gradient evaluation: see gradient.h for the manual. */
#include "gen/gradient.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* GIMP's EPSILON: shorter segments, and handles closer to a segment end,
   count as zero. */
#define GRADIENT_EPSILON 1e-10
/* gimp_rgb_to_hsv calls a colour grey (hue 0, saturation 0) when its
   channels differ by no more than this. */
#define GRADIENT_GREY_SPREAD 0.0001f
#define GRADIENT_PI 3.14159265358979f
#define GRADIENT_LN2 0.693147180559945f
#define GRADIENT_SQRT2 1.41421356237310f
#define GRADIENT_SQRT1_2 0.707106781186548f
/* 2^24: brings a subnormal float into the normal range. */
#define GRADIENT_SUBNORMAL_SCALE 16777216.0f
#define GRADIENT_SUBNORMAL_SCALE_BITS 24
/* Below 2^-149 a float is zero. */
#define GRADIENT_EXP2_MIN (-149.0f)
#define GRADIENT_FLOAT_EXPONENT_BIAS 127
#define GRADIENT_FLOAT_MANTISSA_BITS 23
#define GRADIENT_FLOAT_MIN_EXPONENT (-126)
#define GRADIENT_U8_MAX 255.0f

/* ------------------------------------------------------------ exact maths */

/* The float 2^n for n in [-126, 127], built from its bits. */
static float gradient_pow2i(int n)
{
    uint32_t bits = (uint32_t)(n + GRADIENT_FLOAT_EXPONENT_BIAS) << GRADIENT_FLOAT_MANTISSA_BITS;
    float value;
    memcpy(&value, &bits, sizeof value);
    return value;
}

/* log2((1 + s) / (1 - s)) = 2 atanh(s) / ln 2 for |s| < 0.172: the
   series s (1 + s^2/3 + s^4/5 + ...) has converged to float precision by
   s^9. (Series are loops here: smaller than written out, same roundings.) */
#define GRADIENT_ATANH_TERMS 5
static float gradient_log2_atanh(float s)
{
    float s2 = s * s, series = 0.0f;
    for (int k = GRADIENT_ATANH_TERMS - 1; k >= 0; k--)
        series = series * s2 + 1.0f / (float)(2 * k + 1);
    return 2.0f * s * series / GRADIENT_LN2;
}

/* log2(v) for v > 0: the exponent from the float's bits, the mantissa m,
   folded into [sqrt(1/2), sqrt(2)], as (1 + s) / (1 - s) with
   s = (m - 1) / (m + 1). */
static float gradient_log2(float v)
{
    int exponent = 0;
    if (v < FLT_MIN) {
        v *= GRADIENT_SUBNORMAL_SCALE;
        exponent = -GRADIENT_SUBNORMAL_SCALE_BITS;
    }
    uint32_t bits;
    memcpy(&bits, &v, sizeof bits);
    exponent += (int)(bits >> GRADIENT_FLOAT_MANTISSA_BITS) - GRADIENT_FLOAT_EXPONENT_BIAS;
    bits = (bits & ((1u << GRADIENT_FLOAT_MANTISSA_BITS) - 1u)) |
           ((uint32_t)GRADIENT_FLOAT_EXPONENT_BIAS << GRADIENT_FLOAT_MANTISSA_BITS);
    float mantissa;
    memcpy(&mantissa, &bits, sizeof mantissa);
    if (mantissa > GRADIENT_SQRT2) {
        mantissa *= 0.5f;
        exponent++;
    }
    return (float)exponent + gradient_log2_atanh((mantissa - 1.0f) / (mantissa + 1.0f));
}

/* log2 of the handle position middle / GRADIENT_MIDDLE_ONE. A handle near
   the right end is just below 1, where the float fraction would have lost
   the digits the curve's steep exponent depends on, so s comes from the
   exact integers there. */
static float gradient_log2_middle(unsigned middle)
{
    if ((float)middle > GRADIENT_MIDDLE_ONE * GRADIENT_SQRT1_2)
        return gradient_log2_atanh(((float)middle - (float)GRADIENT_MIDDLE_ONE) /
                                   ((float)middle + (float)GRADIENT_MIDDLE_ONE));
    return gradient_log2((float)middle / (float)GRADIENT_MIDDLE_ONE);
}

/* 2^y for y <= 0: the nearest integer n goes into the exponent bits, the
   rest r in [-1/2, 1/2] through e^(r ln 2)'s Taylor series,
   1 + t (1 + t/2 (1 + t/3 (...))), converged to float precision by t^7. */
#define GRADIENT_EXP_TERMS 7
static float gradient_exp2_nonpositive(float y)
{
    if (y < GRADIENT_EXP2_MIN)
        return 0.0f;
    int n = -(int)(0.5f - y); /* 0.5 - y > 0, so the cast floors */
    float t = (y - (float)n) * GRADIENT_LN2;
    float e = 1.0f;
    for (int k = GRADIENT_EXP_TERMS; k > 0; k--)
        e = 1.0f + t / (float)k * e;
    if (n < GRADIENT_FLOAT_MIN_EXPONENT) /* subnormal result: scale in two steps */
        return e * gradient_pow2i(n / 2) * gradient_pow2i(n - n / 2);
    return e * gradient_pow2i(n);
}

/* cos(pi f) for f in [0, 1]: the Taylor series in x = pi f on [0, pi/2]
   (the upper half mirrored), 1 - x^2/2 (1 - x^2/12 (1 - x^2/30 (...))),
   converged to float precision by x^12. */
#define GRADIENT_COS_TERMS 6
static float gradient_cos_pi(float f)
{
    float sign = 1.0f;
    if (f > 0.5f) {
        f = 1.0f - f;
        sign = -1.0f;
    }
    float x = f * GRADIENT_PI;
    float x2 = x * x, c = 1.0f;
    for (int k = GRADIENT_COS_TERMS; k > 0; k--)
        c = 1.0f - x2 / (float)(2 * k * (2 * k - 1)) * c;
    return sign * c;
}

/* ------------------------------------------------------------ blending */

/* The straight line bent at the handle: 0 at the left end, 1/2 at the
   middle, 1 at the right end. Double, like everything that feeds the
   sphere functions: their quarter circles stand vertical at one end, where
   a float's 6e-8 steps in the position would show as 3e-4 in colour. */
static double gradient_linear_factor(double middle, double pos)
{
    if (pos <= middle)
        return middle < GRADIENT_EPSILON ? 0.0 : 0.5 * pos / middle;
    double right_part = 1.0 - middle;
    if (right_part < GRADIENT_EPSILON)
        return 1.0;
    return 0.5 + 0.5 * (pos - middle) / right_part;
}

/* middle_units: the handle in GRADIENT_MIDDLE_ONE units; pos: 0..1
   through the segment. */
static float gradient_factor(unsigned blend, unsigned middle_units, double pos)
{
    double middle = (double)middle_units / GRADIENT_MIDDLE_ONE;
    double linear = gradient_linear_factor(middle, pos);
    switch (blend) {
    case GRADIENT_CURVED:
        /* pos^(ln 1/2 / ln middle) puts 1/2 at the handle: GIMP's power
           curve, written as 2^(-log2 pos / log2 middle). */
        if (middle < GRADIENT_EPSILON)
            return 1.0f;
        if (1.0 - middle < GRADIENT_EPSILON)
            return 0.0f;
        if (pos <= 0.0)
            return 0.0f;
        return gradient_exp2_nonpositive(-gradient_log2((float)pos) /
                                         gradient_log2_middle(middle_units));
    case GRADIENT_SINE:
        /* (sin(pi l - pi/2) + 1) / 2, the same as (1 - cos(pi l)) / 2. */
        return 0.5f * (1.0f - gradient_cos_pi((float)linear));
    case GRADIENT_SPHERE_INCREASING: {
        double to_end = linear - 1.0; /* a quarter circle bulging up */
        return (float)sqrt(1.0 - to_end * to_end);
    }
    case GRADIENT_SPHERE_DECREASING: /* a quarter circle sagging down */
        return (float)(1.0 - sqrt(1.0 - linear * linear));
    case GRADIENT_STEP:
        return pos >= middle ? 1.0f : 0.0f;
    default:
        return (float)linear;
    }
}

/* ------------------------------------------------------------ colour */

enum { GRADIENT_HUE, GRADIENT_SATURATION, GRADIENT_VALUE };

/* GIMP's gimp_rgb_to_hsv: hue in [0, 1], red = 0. */
static void gradient_rgb_to_hsv(const float rgb[3], float hsv[3])
{
    float max = rgb[0], min = rgb[0];
    for (int i = 1; i < 3; i++) {
        if (rgb[i] > max)
            max = rgb[i];
        if (rgb[i] < min)
            min = rgb[i];
    }
    float delta = max - min;
    hsv[GRADIENT_VALUE] = max;
    hsv[GRADIENT_HUE] = 0.0f;
    hsv[GRADIENT_SATURATION] = 0.0f;
    if (delta <= GRADIENT_GREY_SPREAD)
        return;
    hsv[GRADIENT_SATURATION] = delta / max;
    /* Sixths of the circle: red 0, green 2, blue 4; ties go to the first. */
    float hue;
    if (rgb[0] == max)
        hue = (rgb[1] - rgb[2]) / delta;
    else if (rgb[1] == max)
        hue = 2.0f + (rgb[2] - rgb[0]) / delta;
    else
        hue = 4.0f + (rgb[0] - rgb[1]) / delta;
    hue /= 6.0f;
    if (hue < 0.0f)
        hue += 1.0f;
    else if (hue > 1.0f)
        hue -= 1.0f;
    hsv[GRADIENT_HUE] = hue;
}

/* GIMP's gimp_hsv_to_rgb. */
static void gradient_hsv_to_rgb(const float hsv[3], float rgb[3])
{
    float value = hsv[GRADIENT_VALUE], saturation = hsv[GRADIENT_SATURATION];
    if (saturation == 0.0f) {
        rgb[0] = rgb[1] = rgb[2] = value;
        return;
    }
    float hue = hsv[GRADIENT_HUE];
    if (hue >= 1.0f) /* GIMP maps 1 to 0; rounding may also land a hair above */
        hue -= 1.0f;
    hue *= 6.0f;
    int sector = (int)hue;
    float f = hue - (float)sector;
    /* The four levels a channel takes: full, falling, rising, floor. */
    enum { FULL, FALLING, RISING, FLOOR };
    float level[4] = {
        value,
        value * (1.0f - saturation * f),
        value * (1.0f - saturation * (1.0f - f)),
        value * (1.0f - saturation),
    };
    static const uint8_t sector_levels[6][3] = {
        { FULL, RISING, FLOOR }, { FALLING, FULL, FLOOR }, { FLOOR, FULL, RISING },
        { FLOOR, FALLING, FULL }, { RISING, FLOOR, FULL }, { FULL, FLOOR, FALLING },
    };
    for (int i = 0; i < 3; i++)
        rgb[i] = level[sector_levels[sector][i]];
}

/* The hue a fraction factor of the way round from left to right, turning
   the way the colouring says; equal hues make a full turn. */
static float gradient_blend_hue(unsigned coloring, float left, float right, float factor)
{
    if (coloring == GRADIENT_HSV_CCW) {
        if (left < right)
            return left + (right - left) * factor;
        float hue = left + (1.0f - (left - right)) * factor;
        return hue > 1.0f ? hue - 1.0f : hue;
    }
    if (right < left)
        return left - (left - right) * factor;
    float hue = left - (1.0f - (right - left)) * factor;
    return hue < 0.0f ? hue + 1.0f : hue;
}

/* ------------------------------------------------------------ public */

void gradient_sample(const gradient *g, float x, float rgba_out[4])
{
    if (!(x >= 0.0f)) /* also catches NaN */
        x = 0.0f;
    if (x > 1.0f)
        x = 1.0f;

    /* Joints in double, as GIMP has them (see right_rest). */
    const gradient_segment *segment = g->segments;
    const gradient_segment *last = segment + g->segment_count - 1;
    double left = 0.0, right = (double)segment->right + segment->right_rest;
    while (segment < last && x >= right) {
        segment++;
        left = right;
        right = (double)segment->right + segment->right_rest;
    }

    double length = right - left;
    unsigned middle = GRADIENT_MIDDLE_ONE / 2; /* GIMP's choice for a zero-width segment */
    double pos = 0.5;
    if (length >= GRADIENT_EPSILON) {
        middle = segment->middle;
        pos = (x - left) / length;
    }
    float factor = gradient_factor(segment->blend, middle, pos);

    float ends[2][4];
    for (int side = 0; side < 2; side++)
        for (int i = 0; i < 4; i++)
            ends[side][i] = (float)segment->rgba[side][i] / (float)GRADIENT_COLOR_ONE;

    if (segment->coloring == GRADIENT_RGB) {
        for (int i = 0; i < 3; i++)
            rgba_out[i] = ends[0][i] + (ends[1][i] - ends[0][i]) * factor;
    } else {
        float hsv[2][3];
        gradient_rgb_to_hsv(ends[0], hsv[0]);
        gradient_rgb_to_hsv(ends[1], hsv[1]);
        float blended[3];
        for (int i = GRADIENT_SATURATION; i <= GRADIENT_VALUE; i++)
            blended[i] = hsv[0][i] + (hsv[1][i] - hsv[0][i]) * factor;
        blended[GRADIENT_HUE] = gradient_blend_hue(segment->coloring, hsv[0][GRADIENT_HUE],
                                                   hsv[1][GRADIENT_HUE], factor);
        gradient_hsv_to_rgb(blended, rgba_out);
    }
    rgba_out[3] = ends[0][3] + (ends[1][3] - ends[0][3]) * factor;
}

void gradient_sample_u8(const gradient *g, float x, uint8_t rgba_out[4])
{
    float rgba[4];
    gradient_sample(g, x, rgba);
    for (int i = 0; i < 4; i++)
        rgba_out[i] = (uint8_t)(rgba[i] * GRADIENT_U8_MAX + 0.5f);
}
