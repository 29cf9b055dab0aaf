uniform vec4 u_color;
in vec2 v_uv;
out vec4 o_color;

void main()
{
    o_color = u_color;
}
