/* sys_loop.c — sys_run for the desktop backends (SDL, Win32): a blocking
 * loop over their sys_open, sys_poll, sys_swap and sys_close. The browser
 * cannot block, so sys/web/ runs the same calls from its animation frames. */
#include "sys/sys.h"

sys_result sys_run(const sys_app_desc *app)
{
    sys_result opened = sys_open(&app->window);
    if (opened != SYS_OK) {
        sys_close();
        return opened;
    }
    if (app->init(app->user)) {
        for (;;) {
            sys_input input = sys_poll();
            if (!app->frame(&input, app->user))
                break;
            sys_swap();
        }
    }
    app->cleanup(app->user);
    sys_close();
    return SYS_OK;
}
