/* wgl_win32.c — see wgl_win32.h. */
#include "sys/win32/wgl_win32.h"

/* From WGL_ARB_create_context and WGL_EXT_swap_control; mingw's headers
 * do not carry wglext.h. */
#define WGL_CONTEXT_MAJOR_VERSION_ARB 0x2091
#define WGL_CONTEXT_MINOR_VERSION_ARB 0x2092
#define WGL_CONTEXT_PROFILE_MASK_ARB 0x9126
#define WGL_CONTEXT_CORE_PROFILE_BIT_ARB 0x0001
typedef HGLRC(WINAPI *wgl_create_context_attribs)(HDC, HGLRC, const int *);
typedef BOOL(WINAPI *wgl_swap_interval)(int);

static HMODULE wgl_opengl32;

HGLRC wgl_context_create(HDC dc)
{
    PIXELFORMATDESCRIPTOR format = {
        .nSize = sizeof format,
        .nVersion = 1,
        .dwFlags = PFD_DRAW_TO_WINDOW | PFD_SUPPORT_OPENGL | PFD_DOUBLEBUFFER,
        .iPixelType = PFD_TYPE_RGBA,
        .cColorBits = 32,
        .cDepthBits = 24,
        .iLayerType = PFD_MAIN_PLANE,
    };
    if (!SetPixelFormat(dc, ChoosePixelFormat(dc, &format), &format))
        return 0;
    /* wglCreateContextAttribsARB is itself an extension: it can only be
     * looked up while some context is current, so a legacy one comes
     * first and goes once the real one exists. */
    HGLRC legacy = wglCreateContext(dc);
    if (!legacy || !wglMakeCurrent(dc, legacy))
        return 0;
    wgl_create_context_attribs create =
        (wgl_create_context_attribs)(void *)wglGetProcAddress("wglCreateContextAttribsARB");
    static const int attribs[] = {WGL_CONTEXT_MAJOR_VERSION_ARB, 3, WGL_CONTEXT_MINOR_VERSION_ARB, 3,
                                  WGL_CONTEXT_PROFILE_MASK_ARB, WGL_CONTEXT_CORE_PROFILE_BIT_ARB, 0};
    HGLRC context = create ? create(dc, 0, attribs) : 0;
    wglMakeCurrent(dc, context);
    wglDeleteContext(legacy);
    if (!context)
        return 0;
    wgl_swap_interval swap_interval = (wgl_swap_interval)(void *)wglGetProcAddress("wglSwapIntervalEXT");
    if (swap_interval)
        swap_interval(1);
    return context;
}

void *wgl_proc(const char *name)
{
    void *proc = (void *)wglGetProcAddress(name);
    /* Some drivers answer 1, 2, 3 or -1 instead of 0 for "not here". */
    if ((uintptr_t)proc + 1 <= 4)
        proc = 0;
    if (!proc) {
        if (!wgl_opengl32)
            wgl_opengl32 = LoadLibraryA("opengl32.dll");
        proc = (void *)GetProcAddress(wgl_opengl32, name);
    }
    return proc;
}

HWND wgl_window_create(DWORD style, int x, int y, int width, int height, const char *title, WNDPROC proc,
                       HCURSOR cursor)
{
    static ATOM window_class;
    HINSTANCE instance = GetModuleHandleA(0);
    if (!window_class) {
        WNDCLASSA description = {
            .style = CS_OWNDC,
            .lpfnWndProc = proc,
            .hInstance = instance,
            .hCursor = cursor,
            .lpszClassName = "MissingMesh",
        };
        window_class = RegisterClassA(&description);
    }
    return CreateWindowExA(0, "MissingMesh", title, style, x, y, width, height, 0, 0, instance, 0);
}
