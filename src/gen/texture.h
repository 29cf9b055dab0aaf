/* texture.h — colour textures from noise and a gradient (SPEC 3.4).
 *
 * Noise + gradient = texture: a midpoint-displacement field is normalised to
 * 0..1 and every value looked up in a gradient. 2-D for the flag, 3-D for the
 * terrain (sampled at world position / scale, so the mountains show no seams),
 * any size: the size is part of the description.
 *
 *     texture_desc rock = {
 *         .noise = {.dims = 3, .size = {64, 64, 64}, .wrap = {1, 1, 1},
 *                   .smoothing = 1.6f, .seed = 7},
 *         .gradient = &gradient_terrain_rock_snow,
 *     };
 *     uint8_t *rgba = malloc(texture_bytes(&rock));
 *     float *scratch = malloc(texture_scratch_bytes(&rock));
 *     texture_generate(&rock, rgba, scratch);   // pure: same desc, same texels
 *
 * Memory is the caller's (OpenKTG habit): rgba receives 4 bytes a texel,
 * x fastest; scratch holds the float field while it is being made.
 */
#ifndef MM_GEN_TEXTURE_H
#define MM_GEN_TEXTURE_H

#include <stddef.h>
#include <stdint.h>

#include "gen/gradient.h"
#include "gen/noise.h"

typedef struct texture_desc {
    noise_desc noise;            /* shape, wrapping, roughness and seed */
    const gradient *gradient;    /* maps the normalised field to colour */
    /* Contrast around the middle before the lookup: 0 or 1 = none, 2 =
     * twice as steep (more of both gradient ends, less in between). */
    float contrast;
} texture_desc;

size_t texture_texel_count(const texture_desc *desc);
size_t texture_bytes(const texture_desc *desc);          /* rgba bytes */
size_t texture_scratch_bytes(const texture_desc *desc);  /* float field bytes */

void texture_generate(const texture_desc *desc, uint8_t *rgba, float *scratch);

#endif
