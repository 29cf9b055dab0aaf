// One-channel glyph atlas with nearest filtering: ink times the colour.
uniform sampler2D u_atlas;
uniform vec4 u_color;
in vec2 v_uv;
out vec4 o_color;

void main()
{
    float ink = texture(u_atlas, v_uv).r;
    o_color = vec4(u_color.rgb, u_color.a * ink);
}
