// Alpha-tested ink: glyph pixels are on or off, so no sorting is needed and
// depth stays correct.
uniform sampler2D u_atlas;
uniform vec4 u_color;
uniform vec3 u_horizon;
uniform float u_fog_density;
in vec2 v_uv;
in float v_distance;
out vec4 o_color;

void main()
{
    // The texel is picked in the shader, at full float precision: a
    // texture unit may round coordinates coarser (the browser's software
    // WebGL does), which moves the big digit's edges by a pixel here and
    // there.
    if (texelFetch(u_atlas, ivec2(v_uv * vec2(textureSize(u_atlas, 0))), 0).r < 0.5)
        discard;
    float fog = 1.0 - exp(-v_distance * u_fog_density);
    // Alpha 0: no light beyond white for the bloom (render.c).
    o_color = vec4(mix(u_color.rgb, u_horizon, fog), 0.0);
}
