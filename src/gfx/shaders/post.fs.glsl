// The bloom (drawn with sky.vs.glsl's full-screen triangle): light
// scattered in the lens and the eye around what is brighter than white.
// The scene target holds the picture, graded and tone-mapped, and in alpha
// an eighth of how far its light is beyond the tone curve's white
// (lit.fs.glsl). Its mipmaps are the blur: each level a box filter of the
// one below, so the bloom costs a few taps and a glint that moves by a
// pixel does not make it flicker.
uniform sampler2D u_scene;
in vec2 v_ndc;
out vec4 o_color;

vec4 stored(vec2 uv, float level)
{
    return textureLod(u_scene, uv, level);
}

void main()
{
    vec2 uv = v_ndc * 0.5 + 0.5;
    // Blurred at two widths (4 and 16 pixels: each tap costs a software
    // GL dearly), the light beyond white glows in the colour around it.
    vec4 glow = stored(uv, 2.0) + stored(uv, 4.0);
    // The picture's own texel, unfiltered: the cheaper read on a software GL.
    vec3 picture = texelFetch(u_scene, ivec2(uv * vec2(textureSize(u_scene, 0))), 0).rgb;
    o_color = vec4(picture + glow.rgb * glow.a * 0.48, 1.0);
}
