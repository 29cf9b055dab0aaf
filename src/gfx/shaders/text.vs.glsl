// Glyph quads in viewport pixels (y down) with their atlas coordinates.
layout(location = 0) in vec4 a_position_uv;
uniform vec2 u_viewport;
out vec2 v_uv;

void main()
{
    v_uv = a_position_uv.zw;
    vec2 ndc = a_position_uv.xy / u_viewport * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
