/* The SDL layer's input as a viewer uses it: Escape, Alt-F4 and closing the
 * window quit, a resize does not, the dev keys come through. Synthetic
 * events go through SDL's own queue (SDL_PushEvent) and the real sys_poll.
 *
 * The window needs a driver without a display: SDL's offscreen driver,
 * named explicitly, gives a real window and, over EGL (llvmpipe here), the
 * GL 3.3 context sys_open asks for. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>

#include <SDL.h>

#include "sys/sys.h"

static int open_window(void **state)
{
    setenv("SDL_VIDEODRIVER", "offscreen", 1);
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    sys_desc desc = {.width = 320, .height = 180};
    sys_result result = sys_open(&desc);
    if (result != SYS_OK) {
        fprintf(stderr, "# sys_open with SDL's offscreen driver failed (%d): %s\n", (int)result, SDL_GetError());
        return -1;
    }
    sys_poll(); /* whatever the window's creation queued */
    return 0;
}

static int close_window(void **state)
{
    sys_close();
    return 0;
}

static void push_key(SDL_Keycode key, Uint16 mod)
{
    SDL_Event event = {0};
    event.type = SDL_KEYDOWN;
    event.key.state = SDL_PRESSED;
    event.key.keysym.sym = key;
    event.key.keysym.scancode = SDL_GetScancodeFromKey(key);
    event.key.keysym.mod = mod;
    event.key.windowID = SDL_GetWindowID(SDL_GL_GetCurrentWindow());
    assert_int_equal(SDL_PushEvent(&event), 1);
}

static void push_window_event(Uint8 what, int data1, int data2)
{
    SDL_Event event = {0};
    event.type = SDL_WINDOWEVENT;
    event.window.event = what;
    event.window.data1 = data1;
    event.window.data2 = data2;
    event.window.windowID = SDL_GetWindowID(SDL_GL_GetCurrentWindow());
    assert_int_equal(SDL_PushEvent(&event), 1);
}

static void escape_quits(void **state)
{
    push_key(SDLK_ESCAPE, KMOD_NONE);
    if (!sys_poll().quit)
        fail_msg("pressing Escape did not quit: the film would play on");
}

static void alt_f4_quits(void **state)
{
    push_key(SDLK_F4, KMOD_LALT);
    if (!sys_poll().quit)
        fail_msg("pressing Alt-F4 did not quit: a fullscreen film without a window manager could not be left");
}

static void f4_without_alt_does_not_quit(void **state)
{
    push_key(SDLK_F4, KMOD_NONE);
    if (sys_poll().quit)
        fail_msg("F4 alone quit the film: only Alt-F4 should");
}

static void closing_the_window_quits(void **state)
{
    /* What the close button gives the program: the window's close request
     * and, as it is the last window, SDL's quit event (SDL sends both; a
     * pushed close request alone would not make the second). */
    push_window_event(SDL_WINDOWEVENT_CLOSE, 0, 0);
    SDL_Event quit = {.type = SDL_QUIT};
    assert_int_equal(SDL_PushEvent(&quit), 1);
    if (!sys_poll().quit)
        fail_msg("closing the window did not quit: the film would play on with no window");
}

static void resizing_the_window_does_not_quit(void **state)
{
    push_window_event(SDL_WINDOWEVENT_RESIZED, 640, 360);
    push_window_event(SDL_WINDOWEVENT_SIZE_CHANGED, 640, 360);
    sys_input input = sys_poll();
    if (input.quit)
        fail_msg("resizing the window quit the film");
    int width = 0, height = 0;
    sys_drawable_size(&width, &height);
    assert_true(width > 0 && height > 0);
}

static void other_keys_play_on_and_reach_the_film(void **state)
{
    push_key(SDLK_SPACE, KMOD_NONE);
    push_key(SDLK_LEFT, KMOD_NONE);
    push_key(SDLK_a, KMOD_NONE);
    sys_input input = sys_poll();
    if (input.quit)
        fail_msg("Space, Left or A quit the film: only Escape, Alt-F4 and closing should");
    if (input.key_count != 2 || input.keys[0] != SYS_KEY_SPACE || input.keys[1] != SYS_KEY_LEFT)
        fail_msg("Space and Left did not reach the film (%d keys seen): pause and seek would not work",
                 input.key_count);
}

static void a_quiet_poll_does_not_quit(void **state)
{
    sys_input input = sys_poll();
    if (input.quit || input.key_count)
        fail_msg("with no input the film quit or saw a key press");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_quiet_poll_does_not_quit),
        cmocka_unit_test(escape_quits),
        cmocka_unit_test(alt_f4_quits),
        cmocka_unit_test(f4_without_alt_does_not_quit),
        cmocka_unit_test(closing_the_window_quits),
        cmocka_unit_test(resizing_the_window_does_not_quit),
        cmocka_unit_test(other_keys_play_on_and_reach_the_film),
    };
    return cmocka_run_group_tests(tests, open_window, close_window);
}
