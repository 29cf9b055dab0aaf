#include "gen/texture.h"

size_t texture_texel_count(const texture_desc *desc)
{
    return noise_count(&desc->noise);
}

size_t texture_bytes(const texture_desc *desc)
{
    return texture_texel_count(desc) * 4;
}

size_t texture_scratch_bytes(const texture_desc *desc)
{
    return texture_texel_count(desc) * sizeof(float);
}

void texture_generate(const texture_desc *desc, uint8_t *rgba, float *scratch)
{
    size_t count = texture_texel_count(desc);
    noise_generate(&desc->noise, scratch);
    noise_normalize(scratch, count, 0.0f, 1.0f);
    float contrast = desc->contrast > 0 ? desc->contrast : 1.0f;
    for (size_t i = 0; i < count; i++) {
        float x = (scratch[i] - 0.5f) * contrast + 0.5f;
        gradient_sample_u8(desc->gradient, x, rgba + i * 4);
    }
}
